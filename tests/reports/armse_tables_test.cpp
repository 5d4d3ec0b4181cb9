// The threshold-search tables (reports/armse_tables.hpp) on a small made-up grid whose answers
// are worked out by hand below.
#include "reports/armse_tables.hpp"

#include <catch2/catch.hpp>

using namespace pdr::reports;

namespace {
WalkRecord run(const std::string& base, const std::string& value, const std::string& walk, double armse_2d) {
  WalkRecord w;
  w.algorithm = base + "/" + value;
  w.algorithm_id = "PYSHOE";
  w.walk = walk;
  w.grid_base = base;
  w.grid_value = value;
  w.armse_2d_m = armse_2d;
  w.armse_3d_m = armse_2d;
  return w;
}
}  // namespace

TEST_CASE("threshold search: one value for all recordings, tuned per recording, best detector per recording",
          "[reports][armse]") {
  SweepResults r;
  // shoe: value 1e6 is best on t1 (0.030), 1e8 on t2 (0.050); the single best is 1e7
  // (mean 0.045 against 0.0525 and 0.0555). ared: 0.1 only, 0.040 on t1 and 0.070 on t2.
  r.walks = {run("P/shoe", "1e6", "t1", 0.030), run("P/shoe", "1e7", "t1", 0.035), run("P/shoe", "1e8", "t1", 0.051),
             run("P/shoe", "1e6", "t2", 0.075), run("P/shoe", "1e7", "t2", 0.055), run("P/shoe", "1e8", "t2", 0.050),
             run("P/ared", "0.1", "t1", 0.040), run("P/ared", "0.1", "t2", 0.070)};
  auto failed = run("P/ared", "0.2", "t1", 0.010);  // a value that failed on one recording is never the single best
  failed.failure = "diverged";
  r.walks.push_back(failed);
  r.walks.push_back(run("P/ared", "0.2", "t2", 0.001));
  const auto md = grid_best_markdown(r);
  INFO(md);
  CHECK_THAT(md, Catch::Contains("| P/shoe | t1 | 1e6 | 30.0 |"));
  CHECK_THAT(md, Catch::Contains("| P/shoe | t2 | 1e8 | 50.0 |"));
  CHECK_THAT(md, Catch::Contains("| P/shoe | 2 | 1e7 | 45.0 | 40.0 | 40.0 |"));
  CHECK_THAT(md, Catch::Contains("| P/ared | 2 | 0.1 | 55.0 | 20.5 | 20.5 |"));  // per recording: 40 and 1 mm
  // over both entries: t1 min(30, 40) = 30, t2 min(50, 1) = 1
  CHECK_THAT(md, Catch::Contains("| PYSHOE, best entry per recording | 2 | | | 15.5 | 15.5 |"));
}
