// End-to-end on PyShoe's VICON trials: `walk --format pyshoe-vicon` prints PyShoe's stance count
// and ARMSE (PyShoe's reference outputs, reference_pyshoe.json), `bench` takes --format and --set, and bad
// detector settings or recordings exit 2 naming the variable.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "experiments/config.hpp"
#include "tests/support/mat_writer.hpp"
#include "tests/support/pdrbench_exe.hpp"
#include "tests/support/shared_data.hpp"

using Catch::Matchers::Contains;
using pdr::test::run_pdrbench;
using pdr::test::TempDir;

namespace {
const char* kTrial = "datasets/pyshoe-vicon/2017-11-22-11-22-03.mat";

void require_exit2(const pdr::test::ExeRun& r, const std::string& problem) {
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(problem));
  CHECK(r.out.empty());
}
}  // namespace

TEST_CASE("walk --format pyshoe-vicon prints PyShoe's stance count and ARMSE", "[experiments][pyshoe][shared]") {
  TempDir dir;
  const auto file = pdr::test::shared_file(kTrial);
  const auto traj = dir.file("t.csv");
  for (const char* threshold : {"2.75e6", "G_shoe_opt"}) {  // as written, or the trial's stored value
    INFO(threshold);
    const auto r = run_pdrbench(
        dir, {"walk", file, "--format", "pyshoe-vicon", "--algorithm", "PYSHOE", "--set", "stance.detector=shoe",
              "--set", std::string("stance.threshold=") + threshold, "--trajectory", traj});
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(r.out);
    // reference_pyshoe.json, 2017-11-22-11-22-03 shoe: stance_count 1780, armse_2d, armse_3d
    CHECK(j["stationary_samples"] == 1780);
    CHECK(std::abs(j["armse_2d_m"].get<double>() - 0.029988271881262327) < 1e-12);
    CHECK(std::abs(j["armse_3d_m"].get<double>() - 0.044055696454075796) < 1e-12);
    CHECK(j["align_index"] == 756);
    CHECK(j["armse_2d_rounded_m"] == 0.03);
    const auto csv = pdr::test::slurp(traj);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 6491);  // header + one row per sample
  }
}

TEST_CASE("the trials' format aligns the IEZ filters on PyShoe's 0.1 s start window", "[experiments][pyshoe][shared]") {
  // On 2017-11-22-11-52-02 the foot moves after 66 samples (0.33 s): an alignment over the IEZ
  // filters' default 1 s averages the motion into the attitude and the gyro bias.
  TempDir dir;
  const auto walk = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{
        "walk",        pdr::test::shared_file("datasets/pyshoe-vicon/2017-11-22-11-52-02.mat"),
        "--format",    "pyshoe-vicon",
        "--algorithm", "9IEZ",
        "--set",       "stance.detector=shoe",
        "--set",       "stance.threshold=3.25e7"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_pdrbench(dir, args);
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out)["armse_2d_m"].get<double>();
  };
  CHECK(walk({}) < 0.1);                                // m; measured 0.040
  CHECK(walk({"--set", "alignment.seconds=1"}) > 1.0);  // m; measured 3.14
}

TEST_CASE("bench takes --format and --set as walk does", "[experiments][pyshoe][shared]") {
  TempDir dir;
  const auto r =
      run_pdrbench(dir, {"bench", pdr::test::shared_file(kTrial), "--format", "pyshoe-vicon", "--algorithm", "PYSHOE",
                         "--set", "stance.detector=labels", "--set", "stance.labels=zv_ared_opt", "--seconds", "0.05"});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["samples"] == 6490);
  CHECK(j["samples_per_s"].get<double>() > 0.0);
}

TEST_CASE("bad detector settings and recordings exit 2 naming the variable", "[experiments][pyshoe][bad_input]") {
  TempDir dir;
  const auto good = dir.file("trial.mat");
  pdr::test::write_mat(good, pdr::test::pyshoe_trial(400));
  const auto walk = [&](const std::string& file, std::vector<std::string> sets) {
    std::vector<std::string> args{"walk", file, "--format", "pyshoe-vicon", "--algorithm", "PYSHOE"};
    for (auto& s : sets) {
      args.push_back("--set");
      args.push_back(s);
    }
    return run_pdrbench(dir, args);
  };
  require_exit2(walk(good, {"stance.detector=shooe"}),
                "parameter stance.detector is one of paper, shoe, ared, amvd, mbgtd, vicon, labels, gaitmap, adaptive, "
                "got 'shooe'");
  require_exit2(walk(good, {"stance.threshold=-2.75e6"}), "parameter stance.threshold must not be negative");
  require_exit2(walk(good, {"stance.threshold=G_nope_opt"}),
                "trial.mat: parameter stance.threshold names the recording value 'G_nope_opt', which the recording "
                "does not have");
  require_exit2(walk(good, {"stance.detector=labels", "stance.labels=zv_vicon_opt"}),
                "no stance labels 'zv_vicon_opt' (it has: zv_shoe_opt)");
  const pdr::test::MatVar short_labels{"zv_shoe_opt", 1, 399, std::vector<std::int64_t>(399, 1)};
  const auto bad = dir.file("short_labels.mat");
  pdr::test::write_mat(bad, pdr::test::replaced(pdr::test::pyshoe_trial(400), "zv_shoe_opt", &short_labels));
  require_exit2(walk(bad, {}), "short_labels.mat: variable 'zv_shoe_opt' has 399 values, expected 400");
  // the good file runs (at rest throughout) and has no ARMSE only when shorter than index 300
  const auto ok = walk(good, {"stance.detector=labels", "stance.labels=zv_shoe_opt"});
  INFO("stderr: " << ok.err);
  CHECK(ok.exit_code == 0);
}

TEST_CASE("a grid expands into labelled runs", "[experiments][pyshoe][config]") {
  TempDir dir;
  const auto mat = dir.file("trial.mat");
  pdr::test::write_mat(mat, pdr::test::pyshoe_trial(400));
  const std::string text =
      "datasets:\n  - kind: files\n    format: pyshoe-vicon\n    config: C33\n    files:\n      - {path: " + mat +
      "}\nalgorithms:\n  - label: P\n    id: PYSHOE\n    grid: {stance.threshold: {from: 1e6, to: 1e8, count: 3, "
      "scale: log}}\n"
      "  - label: Q\n    id: PYSHOE\n    grid: {stance.threshold: [0.5, G_shoe_opt]}\nconfigurations: [C33]\n";
  const auto c = pdr::experiments::parse_sweep_config(text, dir.file("s.yaml"));
  REQUIRE(c.algorithms.size() == 7);  // each entry first at its own setting, then its grid
  CHECK(c.algorithms[0].label == "P[default]");
  CHECK(c.algorithms[0].grid_value == "default");
  CHECK(c.algorithms[0].parameters.empty());
  CHECK(c.algorithms[1].label == "P[stance.threshold=1e+06]");
  CHECK(c.algorithms[2].grid_value == "1e+07");
  CHECK(c.algorithms[3].grid_base == "P");
  CHECK(c.algorithms[6].label == "Q[stance.threshold=G_shoe_opt]");
  const std::string bad =
      "datasets:\n  - kind: files\n    format: pyshoe-vicon\n    config: C33\n    files:\n      - {path: " + mat +
      "}\nalgorithms:\n  - label: P\n    id: PYSHOE\n    grid: {stance.threshold: [1, -2]}\nconfigurations: [C33]\n";
  CHECK_THROWS_WITH(pdr::experiments::parse_sweep_config(bad, dir.file("b.yaml")),
                    Contains("b.yaml:10") && Contains("must not be negative"));
}
