// The ARMSE and threshold-search tables (reports/armse_tables.hpp) on small made-up runs whose
// answers are worked out by hand below.
#include "reports/armse_tables.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pdr::reports;

namespace {
WalkRecord trial(const std::string& label, const std::string& walk, double a2, double a3) {
  WalkRecord w;
  w.algorithm = label;
  w.walk = walk;
  w.detector = "shoe";
  w.armse_2d_m = a2;
  w.armse_3d_m = a3;
  return w;
}

/// A grid entry's run on a recording: label "G[stance.threshold=<value>]".
WalkRecord grid_run(const std::string& walk, const std::string& value, double a2, double a3) {
  const std::string base = "G";  // copied, not assigned from a literal (GCC 12's false -Wrestrict)
  auto w = trial(base + "[stance.threshold=" + value + "]", walk, a2, a3);
  w.grid_base = base;
  w.grid_value = value;
  return w;
}

SweepResults grid_sweep(const std::string& best_by) {
  SweepResults r;
  if (!best_by.empty()) r.grid_best_by["G"] = best_by;
  // Rounded to mm the three 2-D figures tie (32 mm): PyShoe's rounded rule would take the last.
  r.walks = {grid_run("t1", "1e6", 0.03240, 0.050), grid_run("t1", "1e7", 0.03210, 0.060), grid_run("t1", "1e8", 0.03249, 0.040)};
  r.walks[0].truth = {{"ate_2d_m", 0.2}};
  r.walks[1].truth = {{"ate_2d_m", 0.1}};
  r.walks[2].truth = {{"ate_2d_m", 0.3}};
  r.walks[0].EP = 0.01, r.walks[1].EP = 0.03, r.walks[2].EP = 0.02;
  return r;
}

/// One grid run of entry `base` on recording `walk`.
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

TEST_CASE("armse table: mean and median per entry, a NaN ARMSE is counted as failed, not averaged", "[reports][armse]") {
  SweepResults r;
  r.walks = {trial("P", "a", 0.010, 0.020), trial("P", "b", 0.030, 0.040), trial("P", "c", 0.050, 0.060),
             trial("P", "d", std::nan(""), 0.1)};
  r.walks[0].stored_armse_2d_m = 0.011;
  std::string s;
  REQUIRE_NOTHROW(s = armse_table_markdown(r));
  // runs 4, failed 1 (NaN); 2-D mean = median 30 mm, 3-D 40 mm over a, b, c; stored: a's 11 mm.
  CHECK_THAT(s, Catch::Contains("| P | shoe | 4 | 1 | 30.0 | 30.0 | 40.0 | 40.0 | 11.0 | 11.0 |"));
  r.walks[1].armse_3d_m = std::nan("");
  REQUIRE_NOTHROW(s = armse_table_markdown(r));
  CHECK_THAT(s, Catch::Contains("| P | shoe | 4 | 2 | 30.0 | 30.0 | 40.0 | 40.0 |"));
  for (auto& w : r.walks) w.armse_2d_m = std::nan("");
  REQUIRE_NOTHROW(s = armse_table_markdown(r));
  CHECK_THAT(s, Catch::Contains("| P | - | 4 | 4 | - | - | - | - |"));
}

TEST_CASE("grid best value: the smallest unrounded figure of the chosen metric", "[reports][armse]") {
  const auto by2 = grid_best_markdown(grid_sweep(""));  // default armse_2d
  CHECK_THAT(by2, Catch::Contains("| G | t1 | 1e7 | armse_2d | 32.100 mm |"));
  CHECK_THAT(grid_best_markdown(grid_sweep("armse_3d")), Catch::Contains("| G | t1 | 1e8 | armse_3d | 40.000 mm |"));
  CHECK_THAT(grid_best_markdown(grid_sweep("ate_2d")), Catch::Contains("| G | t1 | 1e7 | ate_2d | 100.000 mm |"));
  CHECK_THAT(grid_best_markdown(grid_sweep("EP")), Catch::Contains("| G | t1 | 1e6 | EP | 0.010000 |"));
  auto tie = grid_sweep("armse_2d");
  tie.walks[2].armse_2d_m = 0.03210;  // an exact tie goes to the later value, as PyShoe's rule
  CHECK_THAT(grid_best_markdown(tie), Catch::Contains("| G | t1 | 1e8 | armse_2d |"));
  auto nan = grid_sweep("armse_2d");
  nan.walks[1].armse_2d_m = std::nan("");  // no figure: not a candidate
  CHECK_THAT(grid_best_markdown(nan), Catch::Contains("| G | t1 | 1e6 | armse_2d | 32.400 mm |"));
  auto failed = grid_sweep("armse_2d");
  failed.walks[1].failure = "diverged";
  CHECK_THAT(grid_best_markdown(failed), Catch::Contains("| G | t1 | 1e6 |"));
  CHECK(grid_best_markdown(grid_sweep("footstep_error_rms")).empty());  // no walk has the figure
}

TEST_CASE("grid metrics: every truth figure without its unit suffix, and EP, abs_ED", "[reports][armse]") {
  const auto m = grid_metrics();
  const auto unit_of = [&](const std::string& name) {
    for (const auto& g : m)
      if (g.name == name) return g.unit;
    return std::string("absent");
  };
  CHECK(unit_of(kDefaultGridMetric) == "m");
  CHECK(unit_of("armse_3d") == "m");
  CHECK(unit_of("max_dist_error") == "m");
  CHECK(unit_of("final_displacement_3d") == "m");
  CHECK(unit_of("EP") == "1");
  CHECK(unit_of("abs_ED") == "1");
  CHECK(unit_of("armse_2d_m") == "absent");
  WalkRecord w;
  w.ED = -0.25;
  CHECK(grid_metric_value(w, "abs_ED") == 0.25);
  CHECK_FALSE(grid_metric_value(w, "armse_2d"));
  w.failure = "diverged";
  CHECK_FALSE(grid_metric_value(w, "abs_ED"));
}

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
  CHECK_THAT(md, Catch::Contains("| P/shoe | t1 | 1e6 | armse_2d | 30.000 mm |"));
  CHECK_THAT(md, Catch::Contains("| P/shoe | t2 | 1e8 | armse_2d | 50.000 mm |"));
  CHECK_THAT(md, Catch::Contains("| P/shoe | armse_2d | 2 | 1e7 | 45.000 mm | 40.000 mm | 40.000 mm |"));
  CHECK_THAT(md, Catch::Contains("| P/ared | armse_2d | 2 | 0.1 | 55.000 mm | 20.500 mm | 20.500 mm |"));  // per recording: 40 and 1 mm
  // over both entries: t1 min(30, 40) = 30, t2 min(50, 1) = 1
  CHECK_THAT(md, Catch::Contains("| PYSHOE, best entry per recording | armse_2d | 2 | | | 15.500 mm | 15.500 mm |"));
}
