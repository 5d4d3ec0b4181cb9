#include "experiments/runner.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "datasets/formats/loader.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "experiments/score.hpp"
#include "experiments/truth_report.hpp"
#include "experiments/walk.hpp"
#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using namespace pdr::experiments;

TEST_CASE("runner: shards K/N") {
  CHECK(parse_shard("2/3").index == 1);
  CHECK(parse_shard("2/3").count == 3);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "1/3x", "/3", ""})
    CHECK_THROWS_AS(parse_shard(bad), std::invalid_argument);
}

TEST_CASE("runner: shard ranges cover the job list once, in order") {
  for (std::size_t total : {0u, 1u, 7u, 480u})
    for (std::size_t n : {1u, 2u, 3u, 7u, 500u}) {
      std::size_t next = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const auto [b, e] = shard_range(total, {k, n});
        CHECK(b == next);
        CHECK(e >= b);
        next = e;
      }
      CHECK(next == total);
    }
}

TEST_CASE("runner: emulating a recording's own configuration changes nothing", "[shared]") {
  const auto file = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto real = pdr::datasets::load_recording(file, {});
  const auto same = emulate_narrower(file, 1, {3, 3}, {3, 3});
  REQUIRE(same.samples.size() == real.samples.size());
  for (std::size_t k = 0; k < real.samples.size(); k += 97) {
    CHECK(same.samples[k].b_f == real.samples[k].b_f);
    CHECK(same.samples[k].b_omega == real.samples[k].b_omega);
  }
}

TEST_CASE("runner: a narrower gyro range clips what the wide one recorded", "[shared]") {
  const auto file = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto wide = pdr::datasets::load_recording(file, {});
  const auto narrow = emulate_narrower(file, 1, {3, 3}, {3, 0});
  CHECK(wide.clipped.gyro_samples == 0);
  CHECK(narrow.clipped.gyro_samples > 0);
  const double limit = 32767.0 / 131.0 * (3.14159265358979323846 / 180.0);  // +-250 deg/s [rad/s]
  for (std::size_t k = 0; k < narrow.samples.size(); ++k) {
    REQUIRE(narrow.samples[k].b_omega.cwiseAbs().maxCoeff() <= limit * (32768.0 / 32767.0) + 1e-12);
    // Below the limit the value is the wide reading re-quantised: within half an LSB of 250 deg/s.
    if (narrow.samples[k].b_omega.cwiseAbs().maxCoeff() < 0.9 * limit)
      REQUIRE((narrow.samples[k].b_omega - wide.samples[k].b_omega).cwiseAbs().maxCoeff() <=
              0.5 / 131.0 * 3.14159265358979323846 / 180.0 + 1e-12);
  }
  CHECK_THROWS_AS(emulate_narrower(file, 1, {3, 0}, {3, 3}), std::invalid_argument);
}

TEST_CASE("runner: real walks grouped by configuration, results do not depend on threads", "[shared]") {
  auto c = parse_sweep_config(
      "datasets: [{kind: real, imus: [1, 2]}]\nalgorithms: [{id: 9IEZ}, {id: 15IEZ+ZARU}]\n"
      "configurations: [C33, C03]\noutputs: {trajectory_stride: 7}\n",
      std::string(PDR_SOURCE_DIR) + "/configs/t.yaml", pdr::test::shared_dir() + "/datasets/iez");
  const auto refs = list_recordings(c);
  REQUIRE(refs.size() == 4);
  CHECK(pdr::engine::config_code(refs[0].config) == "C33");
  CHECK(refs[1].imu == 2);
  CHECK(pdr::engine::config_code(refs[2].config) == "C03");
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = run_sweep(c, one);
  const auto b = run_sweep(c, two);
  REQUIRE(a.walks.size() == 8);
  REQUIRE(b.walks.size() == 8);
  for (std::size_t i = 0; i < a.walks.size(); ++i) {
    CHECK(a.walks[i].job == i);
    CHECK(a.walks[i].EP == b.walks[i].EP);
    CHECK(a.walks[i].ED == b.walks[i].ED);
    CHECK(a.walks[i].trajectory == b.walks[i].trajectory);
    CHECK(a.walks[i].EP > 0.0);
    CHECK(a.walks[i].EP < 0.2);  // a 22 m walk closes within a few metres
    // every 7th sample plus the last one
    CHECK(a.walks[i].trajectory.size() == (a.walks[i].samples - 1) / 7 + 1 + ((a.walks[i].samples - 1) % 7 != 0));
  }
  CHECK(a.walks[0].algorithm == "9IEZ");
  CHECK(a.walks[1].algorithm == "15IEZ+ZARU");
  CHECK(a.walks[0].walk == a.walks[1].walk);
  // a shard holds exactly its slice of the same records
  RunOptions shard;
  shard.shard = parse_shard("2/3");
  const auto s = run_sweep(c, shard);
  const auto [begin, end] = shard_range(8, shard.shard);
  REQUIRE(s.walks.size() == end - begin);
  for (std::size_t i = 0; i < s.walks.size(); ++i) CHECK(s.walks[i].EP == a.walks[begin + i].EP);
}

TEST_CASE("runner: a file format's algorithm defaults apply first, the sweep's parameters over them", "[shared]") {
  // The x-io format sets a 0.0025 s step, timestamped integration, 2 s alignment and a 0.1 s
  // detector window; listing them again must change nothing, overriding one must.
  const std::string file = pdr::test::shared_file("datasets/xio/short_walk.csv");
  const std::string head = "datasets: [{kind: files, format: xio, config: C33, files: [{path: " + file +
                           ", truth: {length_m: 25}}]}]\nconfigurations: [C33]\nalgorithms:\n";
  const auto run = [&](const std::string& algorithms) {
    const auto c = parse_sweep_config(head + algorithms, std::string(PDR_SOURCE_DIR) + "/configs/t.yaml");
    return run_sweep(c, RunOptions{}).walks.at(0);
  };
  const auto plain = run("  - {id: 9IEZ}\n");
  const auto listed =
      run("  - {id: 9IEZ, parameters: {dt: 0.0025, time.use_timestamps: true, alignment.seconds: 2, "
          "stance.window_s: 0.1}}\n");
  const auto fixed_step = run("  - {id: 9IEZ, parameters: {time.use_timestamps: false}}\n");
  REQUIRE(plain.failure.empty());
  CHECK(plain.EP == listed.EP);
  CHECK(plain.ED == listed.ED);
  CHECK(plain.EP < 0.02);  // the x-io short walk closes within 0.5 m with the format's timing
  CHECK(fixed_step.ED != plain.ED);
}

TEST_CASE("runner: a format's setting an algorithm has no parameter for is named once in the results", "[shared]") {
  const std::string file = pdr::test::shared_file("datasets/xio/short_walk.csv");
  const auto c = parse_sweep_config("datasets: [{kind: files, name: xio-twice, format: xio, files: [" + file + ", " +
                                        file + "]}]\nalgorithms: [{id: XIO}, {id: 9IEZ}]\n",
                                    std::string(PDR_SOURCE_DIR) + "/configs/t.yaml");
  const auto r = run_sweep(c, RunOptions{});
  CHECK(r.provenance.settings_not_applied ==
        std::vector<std::string>{"format xio: alignment.seconds = 2 not applied: XIO has no such parameter",
                                 "format xio: stance.window_s = 0.1 not applied: XIO has no such parameter"});
}

namespace {
/// A data root with an fgo folder: both feet standing still for 4 s (truth per sample), the
/// right foot's file with a field that is not a number on line 5.
std::string fgo_root(const std::filesystem::path& root) {
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "fgo");
  std::ofstream l(root / "fgo" / "imuMeasLeft.csv"), r(root / "fgo" / "imuMeasRight.csv"),
      gt(root / "fgo" / "positionGt.csv");
  const char* header = "time_index,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,is_zero_vel\n";
  l << header;
  r << header;
  gt << "time_index,pos_left_x,pos_left_y,pos_left_z,pos_right_x,pos_right_y,pos_right_z\n";
  for (int k = 0; k < 240; ++k) {
    l << k << ",0,0,9.81,0,0,0,1\n";
    r << k << (k == 3 ? ",0,0,9.8x,0,0,0,1\n" : ",0,0,9.81,0,0,0,1\n");
    gt << k << ",1,2,-0.1,1,2.3,-0.1\n";
  }
  return root.string();
}
}  // namespace

TEST_CASE(
    "runner: a catalog dataset forms its own column, a file that cannot be read fails its walks with the reason") {
  const auto root = fgo_root(std::filesystem::temp_directory_path() / "pdr_runner_fgo");
  const std::string yaml = "name: t\ndatasets: [{name: fgo}]\nalgorithms: [{id: 9IEZ}]\n";
  const auto c = parse_sweep_config(yaml, "t.yaml", std::nullopt, root);
  const auto refs = list_recordings(c);
  REQUIRE(refs.size() == 2);
  CHECK(refs[0].column == "fgo");
  const auto r = run_sweep(c, {});
  REQUIRE(r.walks.size() == 2);
  CHECK(r.configurations == std::vector<std::string>{"fgo"});
  const auto& left = r.walks[0];
  CHECK(left.ok());
  CHECK(left.dataset == "fgo");
  CHECK(left.walk_id == "fgo/imuMeasLeft.csv");
  CHECK(left.truth_kind == "trajectory");
  CHECK(*left.truth_value("ate_3d_m") == Approx(0.0).margin(1e-9));  // at rest: the truth's point after translation
  const auto& right = r.walks[1];
  CHECK_FALSE(right.ok());
  CHECK_THAT(right.failure,
             Catch::Contains("cannot load") && Catch::Contains("imuMeasRight.csv:5") && Catch::Contains("9.8x"));
  CHECK(right.walk_id == "fgo/imuMeasRight.csv");
  REQUIRE(r.catalog_datasets.size() == 1);
  CHECK(r.catalog_datasets[0].published.size() == 2);
  std::filesystem::remove_all(root);
}

namespace {
std::string exact(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}
}  // namespace

TEST_CASE("runner: a user's truth file beside each walk scores as the same truth held in memory",
          "[experiments][catalog]") {
  // A user's folder in a foreign layout: ';'-separated, time in ms, g and deg/s, the truth in mm
  // with its own clock starting at the first IMU sample (time_offset).
  namespace sim = pdr::datasets::sim;
  sim::SimulationRequest req;
  const auto walk = sim::simulate_walk(req, 1);
  const auto rec = sim::to_recording(walk, 1, req.config);
  const pdr::test::TempDir dir;
  std::string imu = "ms;ax;ay;az;gx;gy;gz\n", gt = "time;X;Y;Z\n";
  for (const auto& s : rec.samples) {
    imu += exact(s.t_s * 1e3);
    for (int i = 0; i < 3; ++i) (imu += ';') += exact(s.b_f[i] / 9.81);
    for (int i = 0; i < 3; ++i) (imu += ';') += exact(s.b_omega[i] * 180.0 / 3.14159265358979323846);
    imu += "\n";
  }
  for (std::size_t k = 0; k < walk.truth.t_s.size(); ++k)
    gt += exact(walk.truth.t_s[k] * 1e3) + ";" + exact(walk.truth.n_pos[k].x() * 1e3) + ";" +
          exact(walk.truth.n_pos[k].y() * 1e3) + ";" + exact(walk.truth.n_pos[k].z() * 1e3) + "\n";
  const auto file = dir.write("walk_01.csv", imu);
  dir.write("walk_01_gt.csv", gt);
  dir.write("logger.yaml",
            "delimiter: \";\"\nheader: true\ntime: {column: ms, unit: ms}\n"
            "accel: {columns: [ax, ay, az], unit: g, g: 9.81}\ngyro: {columns: [gx, gy, gz], unit: deg/s}\n"
            "nominal_rate: 100 # Hz\n");
  dir.write("mine.yaml",
            "name: mine\nformat: logger.yaml\nfiles: \"walk_??.csv\"\ntruth:\n  kind: trajectory\n  file:\n"
            "    path: \"{name}_gt.csv\"\n    delimiter: \";\"\n    columns: {t: time, x: X, y: Y, z: Z}\n"
            "    time_unit: ms\n    time_offset: " +
                exact(rec.samples.front().t_s) +
                " # s\n"
                "    position_unit: mm\n    frame: simulator's navigation frame, z up\n");
  const auto sweep = dir.write("sweep.yaml", "datasets: [{description: mine.yaml}]\nalgorithms: [{id: 15IEZ+ZARU}]\n");
  const auto r = run_sweep(load_sweep_config(sweep), RunOptions{});
  REQUIRE(r.walks.size() == 1);
  const auto& w = r.walks[0];
  REQUIRE(w.failure.empty());
  CHECK(w.truth_kind == "trajectory");
  double from_file = -1.0;
  for (const auto& [k, v] : w.truth)
    if (k == "ate_2d_m") from_file = v;
  // The same walk with the simulator's truth put in by hand (times on the IMU's clock).
  WalkInput in;
  in.file = file;
  in.format = dir.file("logger.yaml");
  auto loaded = load_walk(in);
  pdr::datasets::TrajectoryTruth t;
  for (std::size_t k = 0; k < walk.truth.t_s.size(); ++k) t.t_s.push_back(walk.truth.t_s[k] + rec.samples.front().t_s);
  t.pos_m = walk.truth.n_pos;
  loaded.recording.truth = t;
  auto a = make_algorithm_or_throw("15IEZ+ZARU");
  configure_walk_algorithm(*a, &loaded.format, "", {});
  const auto run = a->run(pdr::datasets::run_input(loaded.recording));
  double in_memory = -2.0;
  for (const auto& [k, v] : score(loaded.recording, run).truth)
    if (k == "ate_2d_m") in_memory = v;
  CHECK(from_file == Approx(in_memory).margin(1e-9));  // 17-digit text: the same truth to rounding
  CHECK(from_file > 0.0);
  CHECK(from_file < 0.5);  // the filter follows the simulated foot: an ATE of decimetres on a 22 m walk
}

TEST_CASE("runner: the sweep lists each walk by the id its loader gives it", "[shared]") {
  const auto c = parse_sweep_config("datasets: [{name: gaitmap}, {name: iez}, {name: xio}]\nalgorithms: [{id: 9IEZ}]\n",
                                    std::string(PDR_SOURCE_DIR) + "/configs/t.yaml", std::nullopt,
                                    pdr::test::shared_file("datasets"));
  const auto refs = list_recordings(c);
  REQUIRE(refs.size() == 2 + 28 + 2);  // gaitmap's two feet, 14 prototype files x 2 IMUs, 2 x-io walks
  for (const auto& ref : refs) {
    INFO(ref.path << " IMU " << ref.imu);
    CHECK(materialize(c, ref).recording.id == ref.id);
  }
  CHECK(refs[0].id == "imu_sample.csv#left");
}
