#include "reports/walks_csv.hpp"

#include <catch2/catch.hpp>
#include <sstream>

using namespace pdr::reports;

namespace {
/// The comma-separated cells of each line (the fixtures hold no quoted commas).
std::vector<std::vector<std::string>> cells(const std::string& csv) {
  std::vector<std::vector<std::string>> out;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    out.emplace_back();
    std::size_t pos = 0;
    while (true) {
      const auto end = line.find(',', pos);
      out.back().push_back(line.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
      if (end == std::string::npos) break;
      pos = end + 1;
    }
  }
  return out;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  REQUIRE(it != header.end());
  return static_cast<std::size_t>(it - header.begin());
}
}  // namespace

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
  CHECK_THAT(csv, Catch::Contains(",,,,,,0,0,"));
  CHECK_THAT(csv, Catch::EndsWith(",\"never at rest, \"\"stance\"\" empty\"\n"));
}

TEST_CASE("walks.csv: the truth figures have columns, empty where a walk lacks them or failed") {
  SweepResults r;
  WalkRecord vicon;  // a PyShoe trial as listed files: ARMSE without a catalog truth
  vicon.algorithm = "PYSHOE/shoe";
  vicon.walk = "2017-11-22-11-22-03.mat";
  vicon.detector = "shoe";
  vicon.armse_2d_m = 0.0321;
  vicon.armse_3d_m = 0.0456;
  vicon.stored_armse_2d_m = 0.032;
  vicon.grid_base = "PYSHOE/shoe";
  vicon.grid_value = "2.75e6";
  vicon.truth_kind = "trajectory";
  WalkRecord gaitmap;  // a catalog walk: truth figures by name
  gaitmap.job = 1;
  gaitmap.algorithm = "9IEZ";
  gaitmap.truth_kind = "trajectory";
  gaitmap.truth = {{"ate_2d_m", 0.125}, {"max_dist_error_m", 0.5}};
  WalkRecord failed = gaitmap;
  failed.job = 2;
  failed.failure = "diverged";
  r.walks = {vicon, gaitmap, failed};
  const auto t = cells(walks_csv(r));
  REQUIRE(t.size() == 4);
  const auto& h = t[0];
  for (const auto& row : t) CHECK(row.size() == h.size());
  CHECK(h.back() == "failure");
  CHECK(t[1][column(h, "armse_2d_m")] == "0.0321");
  CHECK(t[1][column(h, "armse_3d_m")] == "0.0456");
  CHECK(t[1][column(h, "stored_armse_2d_m")] == "0.032");
  CHECK(t[1][column(h, "detector")] == "shoe");
  CHECK(t[1][column(h, "grid_value")] == "2.75e6");
  CHECK(t[1][column(h, "ate_2d_m")].empty());
  CHECK(t[2][column(h, "ate_2d_m")] == "0.125");
  CHECK(t[2][column(h, "max_dist_error_m")] == "0.5");
  CHECK(t[2][column(h, "armse_2d_m")].empty());
  CHECK(t[2][column(h, "footstep_error_mean_m")].empty());
  CHECK(t[3][column(h, "ate_2d_m")].empty());  // failed: no figures
  CHECK(t[3].back() == "diverged");
  CHECK(std::count(h.begin(), h.end(), "armse_2d_m") == 1);  // the catalog's armse key is not a second column
}
