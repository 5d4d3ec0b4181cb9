// datasets/pyshoe_vicon: one real trial against values read with scipy.io.loadmat (Debian
// python3-scipy 1.10, `d = loadmat("2018-02-22-10-10-56.mat")`), and every bad variable of a
// small trial written through libmatio.
#include "datasets/formats/pyshoe_vicon.hpp"

#include <catch2/catch.hpp>
#include <numeric>

#include "datasets/input_error.hpp"
#include "datasets/formats/loader.hpp"
#include "engine/registry.hpp"
#include "tests/support/mat_writer.hpp"
#include "tests/support/pdrbench_exe.hpp"
#include "tests/support/shared_data.hpp"

using namespace pdr::datasets;
using Catch::Matchers::Contains;
using pdr::test::MatVar;

TEST_CASE("pyshoe-vicon reads a trial as scipy.io.loadmat does", "[datasets][pyshoe][shared]") {
  const auto path = pdr::test::shared_file("datasets/pyshoe-vicon/2018-02-22-10-10-56.mat");
  const auto r = load_recording(path, {});  // *.mat: the auto format picks pyshoe-vicon
  REQUIRE(r.samples.size() == 3247);
  // d["imu"][1234], d["ts"][0, 1234], d["gt"][1234]
  CHECK(r.samples[1234].b_f.x() == 2.8369004192299996);
  CHECK(r.samples[1234].b_f.z() == 9.317289443);
  CHECK(r.samples[1234].b_omega.x() == -0.42534649372100003);
  CHECK(r.samples[1234].b_omega.z() == 0.09918791055680001);
  CHECK(r.samples[1234].t_s == 6.175131192);
  CHECK(r.samples.back().t_s == 16.235001515);
  const auto& gt = std::get<TrajectoryTruth>(r.truth);
  CHECK(gt.per_imu_sample);
  CHECK(gt.z_up);
  CHECK(gt.left_handed);
  REQUIRE(gt.pos_m.size() == 3247);
  CHECK(gt.pos_m[1234].x() == 0.577978977584);
  CHECK(gt.pos_m[1234].y() == -0.646449370599);
  CHECK(gt.pos_m[3246].z() == 0.0965154620685);
  CHECK(gt.t_s[0] == 0.005184945);
  // the README's "path m" of trial 56: 5.39 m
  CHECK(r.true_length_m == Approx(5.39).margin(0.005));
  // d["zv_<d>_opt"].sum() and d["G_<d>_opt"]
  const auto count = [&](const std::string& name) {
    const auto& v = r.labels.at(name);
    REQUIRE(v.size() == 3247);
    return std::accumulate(v.begin(), v.end(), std::size_t{0});
  };
  CHECK(count("zv_shoe_opt") == 1567);
  CHECK(count("zv_ared_opt") == 1582);
  CHECK(count("zv_amvd_opt") == 792);
  CHECK(count("zv_mbgtd_opt") == 511);
  CHECK(count("zv_vicon_opt") == 2025);
  CHECK(r.labels.at("zv_amvd_opt")[1000] == 0);
  CHECK(r.scalars.at("G_shoe_opt") == 30000000.0);
  CHECK(r.scalars.at("G_ared_opt") == 0.22499999999999998);
  CHECK(r.scalars.at("G_mbgtd_opt") == 0.29999999999999993);
  CHECK(r.scalars.at("G_vicon_opt") == 0.175);
  // d["trial_error"] = [[0.041, 0.04, 0.04, 0.05, 0.033]]: slot 2 repeats ARED's
  CHECK(r.scalars.at("trial_error_shoe") == 0.041);
  CHECK(r.scalars.at("trial_error_amvd") == r.scalars.at("trial_error_ared"));
  CHECK(r.scalars.at("trial_error_vicon") == 0.033);
  CHECK(r.scalars.at("best_error") == 0.033);
  LoadOptions o;
  o.format = FileFormat::kPyshoeVicon;
  const auto loaded = load_with_format(path, o);
  CHECK(loaded.format.name == "pyshoe-vicon");
  CHECK(loaded.format.nominal_rate_hz == 200.0);
}

TEST_CASE("pyshoe-vicon refuses each bad variable naming the file and the variable", "[datasets][pyshoe][bad_input]") {
  pdr::test::TempDir dir;
  const std::size_t n = 40;
  const auto good = pdr::test::pyshoe_trial(n);
  const auto path = (dir.path() / "trial.mat").string();
  pdr::test::write_mat(path, good);
  const auto ok = read_pyshoe_vicon(path);
  CHECK(ok.samples.size() == n);
  CHECK(ok.samples[3].b_f.z() == -9.8029);
  CHECK(ok.labels.at("zv_shoe_opt").size() == n);

  const std::vector<double> nan_imu = [&] {
    std::vector<double> v(n * 6, 0.0);
    v[7] = std::nan("");
    return v;
  }();
  const MatVar imu_wrong_cols{"imu", n, 5, std::vector<double>(n * 5, 0.0)};
  const MatVar imu_int{"imu", n, 6, std::vector<std::int64_t>(n * 6, 0)};
  const MatVar imu_nan{"imu", n, 6, nan_imu};
  const MatVar gt_short{"gt", n - 1, 3, std::vector<double>((n - 1) * 3, 0.0)};
  const MatVar ts_short{"ts", 1, n - 2, std::vector<double>(n - 2, 0.0)};
  const MatVar zv_short{"zv_shoe_opt", 1, n - 1, std::vector<std::int64_t>(n - 1, 1)};
  const MatVar zv_double{"zv_shoe_opt", 1, n, std::vector<double>(n, 1.0)};
  const MatVar g_negative{"G_shoe_opt", 1, 1, std::vector<double>{-1.0}};
  const MatVar g_matrix{"G_shoe_opt", 1, 2, std::vector<double>{1.0, 2.0}};
  const struct {
    const char* variable;
    const MatVar* with;
    const char* problem;
  } cases[] = {
      {"imu", nullptr, "variable 'imu' is missing"},
      {"gt", nullptr, "variable 'gt' is missing"},
      {"ts", nullptr, "variable 'ts' is missing"},
      {"imu", &imu_wrong_cols, "variable 'imu' is 40 x 5, expected N x 6"},
      {"imu", &imu_int, "variable 'imu' is int64, expected double"},
      {"imu", &imu_nan, "variable 'imu' has a non-finite value at row 8, column 1"},
      {"gt", &gt_short, "variable 'gt' has 39 rows, expected one per IMU sample (40)"},
      {"ts", &ts_short, "variable 'ts' has 38 values, expected 40"},
      {"zv_shoe_opt", &zv_short, "variable 'zv_shoe_opt' has 39 values, expected 40"},
      {"zv_shoe_opt", &zv_double, "variable 'zv_shoe_opt' is double, expected an integer type"},
      {"G_shoe_opt", &g_negative, "variable 'G_shoe_opt' is -1.000000, expected a positive threshold"},
      {"G_shoe_opt", &g_matrix, "variable 'G_shoe_opt' is 1 x 2, expected a scalar"},
  };
  for (const auto& c : cases) {
    INFO(c.problem);
    const auto bad = (dir.path() / (std::string("bad_") + c.variable + ".mat")).string();
    pdr::test::write_mat(bad, pdr::test::replaced(good, c.variable, c.with));
    try {
      read_pyshoe_vicon(bad);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == bad);
      CHECK_THAT(e.what(), Contains(c.problem));
    }
  }
}

TEST_CASE("a damaged trial that overflows a smoother is a failed run, never non-finite positions",
          "[datasets][pyshoe]") {
  // A fuzz finding (experiments/fuzz/corpus/mat_file/found_16.mat): the MAT layout is sound, the
  // numbers absurd. With the fuzz target's settings 15IEZ+ZARU+RTS's forward pass stayed finite
  // and its backward pass did not, and the run said it succeeded.
  const auto rec = read_pyshoe_vicon(std::string(PDR_SOURCE_DIR) + "/experiments/fuzz/corpus/mat_file/found_16.mat");
  for (auto make : pdr::engine::algorithm_factories()) {
    auto a = make();
    a->set_parameter("dt", 0.005);
    a->set_parameter("alignment.samples", 4);
    a->set_parameter("stance.window", 3);
    const auto r = a->run(rec.samples);
    INFO(a->id() << ": " << (r.ok() ? "ok" : r.diag.failure));
    if (!r.ok()) continue;
    REQUIRE(r.n_pos.size() == rec.samples.size());
    for (const auto& p : r.n_pos) REQUIRE(p.allFinite());
  }
}
