#include "reports/walks_csv.hpp"

#include <catch2/catch.hpp>

using namespace pdr::reports;

TEST_CASE("walks.csv: one row per walk, failures quoted and metrics empty") {
  SweepResults r;
  WalkRecord ok;
  ok.algorithm = "9IEZ";
  ok.config = "C33";
  ok.walk = "w1";
  ok.EP = 0.25;
  ok.ED = -0.5;
  WalkRecord bad = ok;
  bad.job = 1;
  bad.failure = "never at rest, \"stance\" empty";
  r.walks = {ok, bad};
  const auto csv = walks_csv(r);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 3);
  CHECK_THAT(csv, Catch::Contains(",0.25,-0.5,0.5,"));
  CHECK_THAT(csv, Catch::Contains(",,,,,,0,0,\"never at rest, \"\"stance\"\" empty\"\n"));
}
