// The ARMSE and threshold-search tables (reports/armse_tables.hpp) on small made-up runs whose
// answers are worked out by hand below.
#include "reports/armse_tables.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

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
  r.walks = {grid_run("t1", "1e6", 0.03240, 0.050), grid_run("t1", "1e7", 0.03210, 0.060),
             grid_run("t1", "1e8", 0.03249, 0.040)};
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

TEST_CASE("armse table: mean and median per entry, a NaN ARMSE is counted as failed, not averaged",
          "[reports][armse]") {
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
  // leave t1 out: chosen on t2, 1e8, scores 51 on t1; leave t2 out: 1e6, 75 on t2: mean 63.
  // No default run: (i) "-"; one dataset: leave one dataset out "-".
  CHECK_THAT(
      md, Catch::Contains("| P/shoe | armse_2d | 2 | - | 1e7 | 45.000 mm | 63.000 mm | - | 40.000 mm | 40.000 mm |"));
  // ared: leave t1 out chooses 0.2 on t2, which failed on t1; leave t2 out chooses 0.1 (70 on t2)
  CHECK_THAT(md,
             Catch::Contains(
                 "| P/ared | armse_2d | 2 | - | 0.1 | 55.000 mm | 70.000 mm (1 failed) | - | 20.500 mm | 20.500 mm |"));
  // over both entries: t1 min(30, 40) = 30, t2 min(50, 1) = 1
  CHECK_THAT(md,
             Catch::Contains("| PYSHOE, best entry per recording | armse_2d | 2 | | | | | | 15.500 mm | 15.500 mm |"));
}

TEST_CASE("protocols: default, best single, leave one recording / dataset out, oracle, worked by hand",
          "[reports][armse]") {
  // ARMSE 2D [m]   a1 (A)  a2 (A)  b1 (B)
  //   v1           0.020   0.010   0.100   sum 0.130: the best single value, mean 43.333 mm
  //   v2           0.030   0.200   0.030   sum 0.260
  //   default      0.050   0.050   0.050   (i) 50 mm
  // leave a1 out: on a2, b1 v1 0.110 < v2 0.230 -> a1 at v1 0.020; leave a2 out: v1 0.120 >
  // v2 0.060 -> a2 at v2 0.200; leave b1 out: v1 -> 0.100: mean 106.667 mm.
  // leave A out: chosen on b1, v2 -> a1 0.030, a2 0.200; leave B out: v1 -> b1 0.100: 110 mm.
  // oracle: 0.020, 0.010, 0.030: mean and median 20 mm.
  SweepResults r;
  const auto at = [](const std::string& value, const std::string& dataset, const std::string& walk, double a2) {
    auto w = run("G", value, walk, a2);
    w.dataset = dataset;
    w.walk_id = dataset + "/" + walk;
    return w;
  };
  for (const auto& [d, walk, f1, f2] : std::vector<std::tuple<std::string, std::string, double, double>>{
           {"A", "a1", 0.020, 0.030}, {"A", "a2", 0.010, 0.200}, {"B", "b1", 0.100, 0.030}}) {
    r.walks.push_back(at(kGridDefaultValue, d, walk, 0.050));
    r.walks.push_back(at("v1", d, walk, f1));
    r.walks.push_back(at("v2", d, walk, f2));
  }
  const auto md = grid_best_markdown(r);
  INFO(md);
  CHECK_THAT(
      md, Catch::Contains(
              "| G | armse_2d | 3 | 50.000 mm | v1 | 43.333 mm | 106.667 mm | 110.000 mm | 20.000 mm | 20.000 mm |"));
  CHECK_THAT(md, Catch::Contains("| G | a2 | v1 | armse_2d | 10.000 mm |"));  // the default run is no grid value
  // a failed default run is counted, not averaged
  r.walks[0].failure = "diverged";
  CHECK_THAT(grid_best_markdown(r), Catch::Contains("| G | armse_2d | 3 | 50.000 mm (1 failed) | v1 |"));
}

TEST_CASE("choose_grid_value: smallest sum over the chosen recordings, complete values only, ties to the later",
          "[reports][armse]") {
  const double nan = std::nan("");
  const std::vector<std::vector<double>> f{{1.0, 2.0, nan}, {2.0, 1.0, 5.0}, {0.5, 2.5, 1.0}};
  CHECK(choose_grid_value(f, {0, 1}) == 2);  // sums 3, 3, 3: the last
  CHECK(choose_grid_value(f, {0}) == 2);
  CHECK(choose_grid_value(f, {1}) == 1);
  CHECK(choose_grid_value(f, {1, 2}) == 2);  // value 0 lacks recording 2
  CHECK(choose_grid_value({{nan}}, {0}) == -1);
  CHECK(choose_grid_value(f, {}) == -1);
}
