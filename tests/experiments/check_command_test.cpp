// The CI gate: end to end on the paper sweep, and on hand-made result pairs derived from the
// committed baseline (one cell's per-walk values changed), so that a gate ignoring the
// tolerance, the significance, the pairing or the dataset fails a case here.
#include <catch2/catch.hpp>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::ExeRun;
using pdr::test::run_pdrbench;
using pdr::test::TempDir;

namespace {
const std::string kBaseline = std::string(PDR_SOURCE_DIR) + "/reports/baselines/paper.json";
const std::string kPaper = std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml";

/// A baseline with f(walk, index within the cell) applied to every walk record of one cell,
/// checked against that baseline.
ExeRun check_changed_cell(const TempDir& dir, const std::string& baseline, const std::string& algorithm,
                          const std::string& config, int walks, const std::function<void(nlohmann::json&, int)>& f,
                          std::vector<std::string> extra = {}) {
  auto j = nlohmann::json::parse(pdr::test::slurp(baseline));
  int i = 0;
  for (auto& w : j["walks"])
    if (w["algorithm"] == algorithm && w["config"] == config) f(w, i++);
  REQUIRE(i == walks);
  const auto path = dir.write("changed.json", j.dump());
  std::vector<std::string> args{"check", path, "--baseline", baseline};
  args.insert(args.end(), extra.begin(), extra.end());
  auto r = run_pdrbench(dir, args);
  INFO(r.out << r.err);
  return r;
}

/// The paper baseline with f applied to 9IEZ C33 (30 walks; its EP has a coefficient of
/// variation of 0.72).
ExeRun check_changed(const TempDir& dir, const std::function<void(nlohmann::json&, int)>& f,
                     std::vector<std::string> extra = {}) {
  return check_changed_cell(dir, kBaseline, "9IEZ", "C33", 30, f, std::move(extra));
}

auto scale_ep(double factor) {
  return [factor](nlohmann::json& w, int) { w["EP"] = w["EP"].get<double>() * factor; };
}
/// Other seeds: the same values under walk ids the baseline does not have (Welch path).
auto scale_ep_other_walks(double factor) {
  return [factor](nlohmann::json& w, int) {
    w["EP"] = w["EP"].get<double>() * factor;
    auto id = w["walk"].get<std::string>();
    id.replace(id.find("-sim1-"), 6, "-sim2-");
    w["walk"] = id;
  };
}
const std::string kWorseLine = "WORSE      9IEZ               C33  EP";
}  // namespace

TEST_CASE("check: the paper sweep matches its committed baseline, paired on the same walks") {
  TempDir dir;
  REQUIRE(run_pdrbench(dir, {"run", kPaper, "--out", dir.file("run")}).exit_code == 0);
  const auto r = run_pdrbench(dir, {"check", dir.file("run/results.json"), "--baseline", kBaseline});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(
      r.out,
      Catch::Contains(
          "32 cell means compared and 8 per algorithm over all configurations (same walks as the baseline: paired") &&
          Catch::Contains(", 0 significantly worse"));
}

TEST_CASE("check: the sensitivity table's key rows fail the gate on the simulated walks") {
  // Rows of the sensitivity table (docs/results/gate-sensitivity.md, written by
  // experiments/scripts/sensitivity.sh), each set on one
  // algorithm of configs/paper.yaml and checked paired on the same walks, Holm across the 32
  // cells. Measured against the baseline (9IEZ unless named): threshold halved (0.6 -> 0.3
  // rad/s) EP of C00 +247 %; the ZUPT 30 times less trusted, EP of C00 +311 %; every step 1 %
  // long, EP of C33 +44 %; the gyro-bias prior x10, EP of 15IEZ+ZARU over all configurations.
  // The doubled threshold is no row: with the heel-strike ring (docs/methods/simulator.md s4) it lowers
  // simulated abs(ED), as it does on the real walks.
  struct Row {
    std::string algorithm, parameters, flagged;
  };
  const auto row = GENERATE(values<Row>({
      {"9IEZ", "{stance.gyro_threshold: 0.3}}  # rad/s", "WORSE      9IEZ               C00"},
      {"9IEZ", "{ekf.sigma_zupt: 0.3}}  # m/s", "WORSE      9IEZ               C00"},
      {"9IEZ", "{fault.step_error: 0.01}}", "WORSE      9IEZ               C33  EP"},
      {"15IEZ+ZARU", "{ekf.prior_gyro_bias: 0.001}}  # rad/s", "WORSE      15IEZ+ZARU         all  EP"},
  }));
  TempDir dir;
  std::string text = pdr::test::slurp(kPaper);
  const std::string from = "{label: " + row.algorithm + ", id: " + row.algorithm + "}";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(),
               "{label: " + row.algorithm + ", id: " + row.algorithm + ", parameters: " + row.parameters);
  const auto cfg = dir.write("degraded.yaml", text);
  REQUIRE(run_pdrbench(dir, {"run", cfg, "--out", dir.file("run")}).exit_code == 0);
  const auto r = run_pdrbench(dir, {"check", dir.file("run"), "--baseline", kBaseline});
  INFO(row.parameters << "\n" << r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains(row.flagged) && Catch::Contains("same walks as the baseline: paired"));
}

TEST_CASE("check: the real walks match their baseline, a halved detector threshold fails them", "[shared]") {
  // configs/real.yaml: 2 walks per cell (no test possible), 28 per algorithm over all
  // configurations, where the gate judges. On real walks the halved threshold triples abs(ED)
  // of 9IEZ (docs/results/gate-sensitivity.md).
  const std::string real = std::string(PDR_SOURCE_DIR) + "/configs/real.yaml";
  const std::string baseline = std::string(PDR_SOURCE_DIR) + "/reports/baselines/real.json";
  const std::string data = pdr::test::shared_dir() + "/datasets/iez";
  TempDir dir;
  REQUIRE(run_pdrbench(dir, {"run", real, "--data", data, "--out", dir.file("same")}).exit_code == 0);
  const auto same = run_pdrbench(dir, {"check", dir.file("same"), "--baseline", baseline});
  INFO(same.out << same.err);
  CHECK(same.exit_code == 0);
  CHECK_THAT(same.out, Catch::Contains("112 cell means compared and 8 per algorithm") &&
                           Catch::Contains(", 0 significantly worse"));
  std::string text = pdr::test::slurp(real);
  const std::string from = "{label: 9IEZ, id: 9IEZ}";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), "{label: 9IEZ, id: 9IEZ, parameters: {stance.gyro_threshold: 0.3}}  # rad/s");
  REQUIRE(run_pdrbench(dir, {"run", dir.write("degraded.yaml", text), "--data", data, "--out", dir.file("degraded")})
              .exit_code == 0);
  const auto r = run_pdrbench(dir, {"check", dir.file("degraded"), "--baseline", baseline});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("WORSE      9IEZ               all  |ED|"));
}

TEST_CASE("check: a mean worse by more than the tolerance but not significantly passes") {
  // Walks alternately x2.05 and x0.25: the mean EP rises about 27 % (> 10 %), the differences
  // change sign from walk to walk (paired t p = 0.20 by scipy.stats.ttest_rel, before Holm).
  TempDir dir;
  const auto r = check_changed(
      dir, [](nlohmann::json& w, int i) { w["EP"] = w["EP"].get<double>() * (i % 2 == 0 ? 2.05 : 0.25); });
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("moved      9IEZ               C33  EP") && Catch::Contains("(not significant)") &&
                        Catch::Contains("1 moved by more than 10.0 %, 0 significantly worse"));
}

TEST_CASE("check: a significant change within the tolerance passes, --tolerance sets the bound") {
  // Every walk x1.05: +5 %, all 30 differences positive (Wilcoxon exact p = 2 / 2^30).
  TempDir dir;
  const auto r = check_changed(dir, scale_ep(1.05));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("0 moved by more than 10.0 %"));
  const auto tight = check_changed(dir, scale_ep(1.05), {"--tolerance", "0.03"});
  CHECK(tight.exit_code == 1);
  CHECK_THAT(tight.out, Catch::Contains(kWorseLine) && Catch::Contains("(+5.0 %)"));
}

TEST_CASE("check: worse beyond the tolerance and significant fails, a wider tolerance passes it") {
  TempDir dir;
  const auto r = check_changed(dir, scale_ep(1.2));
  CHECK(r.exit_code == 1);
  // Differences proportional to the EP values: on this baseline Shapiro-Wilk keeps normality
  // (p 0.057), so the paired t-test judges.
  CHECK_THAT(r.out, Catch::Contains(kWorseLine) && Catch::Contains("(+20.0 %), paired t p = < 1e-4") &&
                        Catch::Contains("1 significantly worse"));
  CHECK(check_changed(dir, scale_ep(1.2), {"--tolerance", "0.25"}).exit_code == 0);
}

TEST_CASE("check: differences far from normal are judged by Wilcoxon's signed-rank test") {
  TempDir dir;
  // Three walks four times worse, the other 27 by 5 %: the differences are heavily skewed, so
  // Shapiro-Wilk rejects and the signed-rank test judges instead of the t-test.
  const auto r = check_changed(
      dir, [](nlohmann::json& w, int i) { w["EP"] = w["EP"].get<double>() * (i % 10 == 0 ? 4.0 : 1.05); });
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains(kWorseLine) && Catch::Contains("Wilcoxon p = < 1e-4") &&
                        Catch::Contains("1 significantly worse"));
}

TEST_CASE("check: an improvement passes and is reported as better") {
  TempDir dir;
  const auto r = check_changed(dir, scale_ep(0.7));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("better     9IEZ               C33  EP: ") && Catch::Contains("(-30.0 %)") &&
                        Catch::Contains("0 significantly worse"));
}

TEST_CASE("check: runs on other walks of the same dataset go through Welch, which needs a larger change") {
  // The same +20 % on walks the baseline does not hold: Welch p = 0.33 (scipy ttest_ind,
  // equal_var=False), so only the paired path sees it; x3 is significant for Welch too.
  TempDir dir;
  const auto r = check_changed(dir, scale_ep_other_walks(1.2));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("Welch p = ") && Catch::Contains("(some cells paired, the others Welch)"));
  const auto big = check_changed(dir, scale_ep_other_walks(3.0));
  CHECK(big.exit_code == 1);
  CHECK_THAT(big.out, Catch::Contains(kWorseLine) && Catch::Contains("Welch p = "));
}

TEST_CASE("check: results of another dataset kind, or partly shared walks, exit 2 with a message") {
  TempDir dir;
  const auto real = check_changed(dir, [](nlohmann::json& w, int) { w["dataset"] = "real"; });
  CHECK(real.exit_code == 2);
  CHECK_THAT(real.err, Catch::Contains("cell 9IEZ C33 holds real walks, the baseline simulated"));
  const auto half = check_changed(dir, [](nlohmann::json& w, int i) {
    if (i % 2 == 0) scale_ep_other_walks(1.0)(w, i);
  });
  CHECK(half.exit_code == 2);
  CHECK_THAT(half.err, Catch::Contains("shares 15 of its 30 walks with the baseline's 30"));
}

TEST_CASE("check: bad input exits 2") {
  TempDir dir;
  const auto junk = dir.write("junk.json", "{\"schema_version\": 99}");
  CHECK(run_pdrbench(dir, {"check", junk, "--baseline", kBaseline}).exit_code == 2);
  CHECK(run_pdrbench(dir, {"check", dir.file("none.json"), "--baseline", kBaseline}).exit_code == 2);
  CHECK(run_pdrbench(dir, {"check", kBaseline, "--baseline", kBaseline, "--alpha", "2"}).exit_code == 2);
}

namespace {
const std::string kFieldBaseline = std::string(PDR_SOURCE_DIR) + "/reports/baselines/field.json";
}  // namespace

TEST_CASE("check: the field gate matches its committed baseline, each dataset on its own truth figure", "[shared]") {
  TempDir dir;
  const std::string cfg = std::string(PDR_SOURCE_DIR) + "/configs/field-gate.yaml";
  REQUIRE(
      run_pdrbench(dir, {"run", cfg, "--data-root", pdr::test::shared_dir() + "/datasets", "--out", dir.file("run")})
          .exit_code == 0);
  const auto r = run_pdrbench(dir, {"check", dir.file("run"), "--baseline", kFieldBaseline});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  // 4 algorithms x 5 datasets, one figure each; per algorithm: ATE 2D pooled over the three
  // trajectory datasets, the footstep error and the loop's displacement.
  CHECK_THAT(r.out,
             Catch::Contains("20 cell means compared and 12 per algorithm over all configurations (same walks") &&
                 Catch::Contains(", 0 significantly worse"));
}

TEST_CASE("check: on catalog datasets the truth figure is gated, not EP or ED") {
  // gdin (13 walks, footstep truth): its footstep error x1.3 fails (13 positive differences:
  // Wilcoxon exact p = 2 / 2^13, paired t far smaller); EP and ED of walks without a true
  // length are not errors and x10 on them passes.
  TempDir dir;
  const auto worse = check_changed_cell(dir, kFieldBaseline, "15IEZ+ZARU", "gdin", 13, [](nlohmann::json& w, int) {
    auto& g = w["ground_truth"]["footstep_error_mean_m"];
    g = g.get<double>() * 1.3;
  });
  CHECK(worse.exit_code == 1);
  CHECK_THAT(worse.out, Catch::Contains("WORSE      15IEZ+ZARU         gdin footstep_error_mean_m: ") &&
                            Catch::Contains("(+30.0 %)") && Catch::Contains("[13 pairs"));
  // The pooled trajectory row: pyshoe-vicon's ATE x1.3 on its 56 trials.
  const auto ate = check_changed_cell(dir, kFieldBaseline, "9IEZ", "pyshoe-vicon", 56, [](nlohmann::json& w, int) {
    auto& g = w["ground_truth"]["ate_2d_m"];
    g = g.get<double>() * 1.3;
  });
  CHECK(ate.exit_code == 1);
  CHECK_THAT(ate.out, Catch::Contains("WORSE      9IEZ               pyshoe-vicon ate_2d_m") &&
                          Catch::Contains("WORSE      9IEZ               all  ate_2d_m"));
  const auto ep = check_changed_cell(dir, kFieldBaseline, "15IEZ+ZARU", "gdin", 13, [](nlohmann::json& w, int) {
    w["EP"] = w["EP"].get<double>() * 10.0;
    w["ED"] = w["ED"].get<double>() * 10.0;
  });
  CHECK(ep.exit_code == 0);
  CHECK_THAT(ep.out, Catch::Contains("0 moved by more than 10.0 %"));
}

TEST_CASE("check: walks that ran in the baseline and fail now fail the gate") {
  TempDir dir;
  const auto r = check_changed(dir, [](nlohmann::json& w, int i) {
    if (i < 2) w["failure"] = "diverged: non-finite state at sample 7";
  });
  CHECK(r.exit_code == 1);
  CHECK_THAT(
      r.out,
      Catch::Contains("FAILED     9IEZ C33: 2 more of its 30 walks fail than in the baseline (") &&
          Catch::Contains("diverged: non-finite state at sample 7)") &&
          Catch::Contains("0 significantly worse (alpha 0.050, Holm across the 0 tested), 1 cells with walks failing"));
}

TEST_CASE("check: cells the baseline lacks are listed as not compared, --require-all fails on them") {
  // The paper baseline plus an algorithm it never ran (9IEZ's walks under a new label).
  auto j = nlohmann::json::parse(pdr::test::slurp(kBaseline));
  j["algorithms"].push_back({{"id", "9IEZ"}, {"label", "9IEZ-new"}, {"parameters", nlohmann::json::object()}});
  const auto walks = j["walks"];
  for (auto w : walks)
    if (w["algorithm"] == "9IEZ") {
      w["algorithm"] = "9IEZ-new";
      j["walks"].push_back(w);
    }
  TempDir dir;
  const auto path = dir.write("new.json", j.dump());
  const auto r = run_pdrbench(dir, {"check", path, "--baseline", kBaseline});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains(
                        "Not compared (4; nothing guards them):\n  9IEZ-new C00: no such cell in the baseline\n") &&
                        Catch::Contains("  9IEZ-new C33: no such cell in the baseline\n") &&
                        Catch::Contains("32 cell means compared") && Catch::Contains(", 4 not compared\n"));
  const auto strict = run_pdrbench(dir, {"check", path, "--baseline", kBaseline, "--require-all"});
  INFO(strict.out << strict.err);
  CHECK(strict.exit_code == 1);
  CHECK_THAT(strict.out, Catch::Contains("Not compared (4; nothing guards them, --require-all: a failure):\n") &&
                             Catch::Contains("UNGUARDED  9IEZ-new C03: no such cell in the baseline\n"));
  // The baseline against itself: every cell compared, nothing listed, --require-all passes.
  const auto same = run_pdrbench(dir, {"check", kBaseline, "--baseline", kBaseline, "--require-all"});
  CHECK(same.exit_code == 0);
  CHECK_THAT(same.out, !Catch::Contains("Not compared"));
}
