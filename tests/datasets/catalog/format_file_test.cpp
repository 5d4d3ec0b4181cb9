#include "datasets/catalog/format_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "datasets/input_error.hpp"
#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using namespace pdr::datasets;
using pdr::experiments::parse_format_yaml;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_format_yaml(yaml, "my.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("a format description in a few lines of YAML", "[experiments][format_file]") {
  const auto f = parse_format_yaml(R"(
delimiter: ";"
skip_lines: 2
header: true
time: {column: "ts", unit: ms}
gyro: {columns: [gx, gy, gz], unit: deg/s, signs: [1, -1, -1]}
accel: {columns: [5, 6, 7], unit: g, g: 9.80665}
nominal_rate: 200 # Hz
algorithm:
  dt: 0.005 # s
  time.use_timestamps: true
)",
                                   "dir/logger.yaml");
  CHECK(f.name == "logger");
  CHECK(f.delimiter == ';');
  CHECK(f.skip_lines == 2);
  CHECK(f.header);
  CHECK(f.time.name == "ts");
  CHECK(f.time_unit == TimeUnit::kMilliseconds);
  CHECK(f.gyro.unit == SensorUnit::kDegps);
  CHECK(f.gyro.axes[1].name == "gy");
  CHECK(f.gyro.axes[1].sign == -1.0);
  CHECK(f.gyro.axes[0].sign == 1.0);
  CHECK(f.accel.axes[2].number == 7);
  CHECK(f.accel.axes[2].name.empty());
  CHECK(f.g_mps2 == 9.80665);
  CHECK(f.nominal_rate_hz == 200.0);
  REQUIRE(f.algorithm_settings.size() == 2);
  CHECK(f.algorithm_settings[1] == std::pair<std::string, std::string>{"time.use_timestamps", "true"});
  // Reads a file in that layout.
  const auto r = read_csv("exported by logger\nv1\nts;gx;gy;gz;ax;ay;az\n10;0;90;0;0;0;1\n", "x.csv", f);
  CHECK(r.samples[0].t_s == 0.01);
  CHECK(r.samples[0].b_omega.y() == Approx(-pdr::engine::kPi / 2).epsilon(1e-15));
  CHECK(r.samples[0].b_f.z() == 9.80665);
}

TEST_CASE("raw counts with a range index", "[experiments][format_file]") {
  const auto f = parse_format_yaml(
      "time: {column: 1, unit: us}\naccel: {columns: [2, 3, 4], unit: counts, range: 2}\n"
      "gyro: {columns: [5, 6, 7], unit: counts}\n",
      "c.yaml");
  CHECK(f.accel.range == 2);
  CHECK_FALSE(f.gyro.range.has_value());  // from the recording's configuration
}

TEST_CASE("format descriptions: errors name file and line", "[experiments][format_file]") {
  const std::string base =
      "time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n";
  CHECK(error_of(base).empty());
  CHECK_THAT(error_of(base + "colour: red\n"), Catch::Contains("my.yaml:4") && Catch::Contains("unknown key 'colour'"));
  CHECK_THAT(error_of("time: {column: 1, units: s}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], "
                      "unit: rad/s}\n"),
             Catch::Contains("my.yaml:1") && Catch::Contains("unknown key 'units'"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: g}\n"),
             Catch::Contains("my.yaml:3") && Catch::Contains("unknown unit 'g'"));
  CHECK_THAT(
      error_of("time: {column: 1}\naccel: {columns: [2, 3], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
      Catch::Contains("my.yaml:2") && Catch::Contains("3 columns"));
  CHECK_THAT(
      error_of("time: {column: 0}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
      Catch::Contains("my.yaml:1") && Catch::Contains("start at 1"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g, signs: [1, 2, 1]}\ngyro: {columns: [5, "
                      "6, 7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("1 or -1"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: counts, range: 4}\ngyro: {columns: [5, 6, "
                      "7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("0..3"));
  CHECK_THAT(
      error_of("time: {column: t}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
      Catch::Contains("no header"));
  CHECK_THAT(error_of(base + "delimiter: ab\n"), Catch::Contains("my.yaml:4") && Catch::Contains("one character"));
  CHECK_THAT(error_of("time: [1\n"), Catch::Contains("my.yaml:"));
  CHECK_THAT(error_of("accel: {columns: [2, 3, 4], unit: g}\n"), Catch::Contains("missing time"));
}

TEST_CASE("pdrbench walk on the x-io short walk, built-in format and a user's description",
          "[experiments][format_file][shared]") {
  const auto walk = pdr::test::shared_file("datasets/xio/short_walk.csv");
  pdr::test::TempDir d;
  const auto run =
      pdr::test::run_pdrbench(d, {"walk", walk, "--format", "xio", "-a", "15IEZ+ZARU", "--true-length", "25"});
  INFO("stderr: " << run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["samples"] == 16539);
  CHECK(j["format"] == "xio");
  // The file's own irregularities (python check of the CSV): 205 duplicated rows, 25 steps > 10 ms.
  CHECK(j["time_steps"]["use_timestamps"] == true);
  CHECK(j["time_steps"]["zero_steps"] == 205);
  CHECK(j["time_steps"]["gaps"] == 25);
  CHECK_THAT(run.err, Catch::Contains("25 time steps longer than 10 ms"));
  const double d2 = j["displacement_2d_m"], d3 = j["displacement_3d_m"], dist = j["distance_m"];
  // Measured: 2D 0.182 m, 3D 0.356 m (vertical drift 0.31 m), path 24.38 m against the
  // publisher's "about 25 m". 2D bound: EP 0.01 of the 25 m loop, between the authors' 9IEZ on
  // the C33 reference walk (EP 0.0066, reference_9iez.json) and the simulator's
  // acceptance bound 0.012 (docs/methods/simulator.md s5); the
  // publisher's smoother reaches 0.082 m (reference_xio.json). 3D: the same plus the 0.31 m
  // vertical drift a forward-only filter keeps (docs/results/xio.md). A broken time base (fixed 0.01 s steps
  // at 400 Hz) gives metres.
  CHECK(std::isfinite(d2));
  CHECK(d2 < 0.25);
  CHECK(d3 < 0.45);
  CHECK(dist > 23.0);
  CHECK(dist < 27.0);
  CHECK(j["true_length_m"] == 25.0);

  // The same layout described by a user in a few lines (columns by number), same result.
  const auto yaml = d.write("ngimu.yaml",
                            "header: true\n"
                            "time: {column: 1, unit: s}\n"
                            "gyro: {columns: [2, 3, 4], unit: deg/s}\n"
                            "accel: {columns: [5, 6, 7], unit: g}\n"
                            "nominal_rate: 400 # Hz\n"
                            "algorithm:\n"
                            "  dt: 0.0025 # s\n"
                            "  time.use_timestamps: true\n"
                            "  alignment.seconds: 2 # s\n"
                            "  stance.window_s: 0.1 # s\n");
  const auto mine =
      pdr::test::run_pdrbench(d, {"walk", walk, "--format", yaml, "-a", "15IEZ+ZARU", "--true-length", "25"});
  INFO("stderr: " << mine.err);
  REQUIRE(mine.exit_code == 0);
  const auto k = nlohmann::json::parse(mine.out);
  CHECK(k["format"] == "ngimu");
  CHECK(k["displacement_2d_m"] == j["displacement_2d_m"]);
  CHECK(k["displacement_3d_m"] == j["displacement_3d_m"]);
}

TEST_CASE(
    "pdrbench walk -a XIO on the x-io walks: x-io's 82 and 421 mm, format keys XIO lacks are skipped, typos are not",
    "[experiments][format_file][shared]") {
  pdr::test::TempDir d;
  const auto short_walk = pdr::test::run_pdrbench(
      d, {"walk", pdr::test::shared_file("datasets/xio/short_walk.csv"), "--format", "xio", "-a", "XIO"});
  INFO("stderr: " << short_walk.err);
  REQUIRE(short_walk.exit_code == 0);
  const auto s = nlohmann::json::parse(short_walk.out);
  CHECK(std::abs(s["displacement_3d_m"].get<double>() - 0.0815038513861089) < 1e-9);  // reference_xio.json
  CHECK(s["updates"] == 17);  // moving periods (docs/methods/xio-gait-tracking.md s13)
  const auto long_walk = pdr::test::run_pdrbench(
      d, {"walk", pdr::test::shared_file("datasets/xio/long_walk.csv"), "--format", "xio", "-a", "XIO"});
  REQUIRE(long_walk.exit_code == 0);
  CHECK(std::round(nlohmann::json::parse(long_walk.out)["displacement_3d_m"].get<double>() * 1e3) == 421.0);

  const auto csv = d.write("w.csv", "t,ax,ay,az,gx,gy,gz\n0,0,0,9.81,0,0,0\n0.01,0,0,9.81,0,0,0\n");
  const auto yaml = d.write("f.yaml",
                            "header: true\ntime: {column: 1}\naccel: {columns: [2, 3, 4], unit: m/s^2}\n"
                            "gyro: {columns: [5, 6, 7], unit: rad/s}\nalgorithm: {stance.windw_s: 0.1}\n");
  const auto typo = pdr::test::run_pdrbench(d, {"walk", csv, "--format", yaml, "-a", "XIO"});
  CHECK(typo.exit_code == 2);
  CHECK_THAT(typo.err, Catch::Contains("unknown parameter 'stance.windw_s'"));
}

TEST_CASE(
    "stance labels from a CSV column: walk runs on them with stance.detector=labels, bad labels exit 2 with file:line",
    "[experiments][format_file]") {
  pdr::test::TempDir d;
  const auto yaml = d.write("l.yaml",
                            "header: true\ntime: {column: t}\naccel: {columns: [ax, ay, az], unit: m/s^2}\n"
                            "gyro: {columns: [gx, gy, gz], unit: rad/s}\nlabels: {zv_foot: zv, other: 9}\n");
  const auto f = parse_format_yaml(pdr::test::slurp(yaml), yaml);
  REQUIRE(f.labels.size() == 2);
  CHECK(f.labels[0].name == "zv_foot");
  CHECK(f.labels[0].column.name == "zv");
  CHECK(f.labels[1].column.number == 9);
  // 300 samples at rest, at 200 Hz; the foot flagged at rest in 2 of every 3 samples from sample 0.
  std::string csv = "t,ax,ay,az,gx,gy,gz,zv,other\n";
  std::size_t ones = 0;
  for (int k = 0; k < 300; ++k) {
    const int zv = k % 3 != 2;
    ones += static_cast<std::size_t>(zv);
    csv += std::to_string(k * 0.005) + ",0,0,-9.8029,0,0,0," + std::to_string(zv) + ",1\n";
  }
  const auto walk = d.write("w.csv", csv);
  const auto run = pdr::test::run_pdrbench(d, {"walk", walk, "--format", yaml, "-a", "PYSHOE", "--set",
                                               "stance.detector=labels", "--set", "stance.labels=zv_foot"});
  INFO("stderr: " << run.err);
  REQUIRE(run.exit_code == 0);
  const auto j = nlohmann::json::parse(run.out);
  CHECK(j["stationary_samples"] == ones);
  CHECK(j["updates"] == ones - 1);  // zv[0] is never used (docs/methods/pyshoe.md s4.5)
  // The other label column (all ones) gives another count: the labels, not a detector, decide.
  const auto all = pdr::test::run_pdrbench(d, {"walk", walk, "--format", yaml, "-a", "PYSHOE", "--set",
                                               "stance.detector=labels", "--set", "stance.labels=other"});
  REQUIRE(all.exit_code == 0);
  CHECK(nlohmann::json::parse(all.out)["stationary_samples"] == 300);
  const auto missing = pdr::test::run_pdrbench(d, {"walk", walk, "--format", yaml, "-a", "PYSHOE", "--set",
                                                   "stance.detector=labels", "--set", "stance.labels=zv_hand"});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("no stance labels 'zv_hand' (it has: other, zv_foot)"));

  const auto bad_walk =
      d.write("bad.csv", "t,ax,ay,az,gx,gy,gz,zv,other\n0,0,0,-9.8029,0,0,0,1,1\n0.005,0,0,-9.8029,0,0,0,7,1\n");
  const auto b = pdr::test::run_pdrbench(d, {"walk", bad_walk, "--format", yaml, "-a", "PYSHOE", "--set",
                                             "stance.detector=labels", "--set", "stance.labels=zv_foot"});
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Catch::Contains(bad_walk +
                                    ":3: stance labels 'zv_foot' (column 'zv') must be 0 or 1 (1 = at rest), got 7"));
  const auto short_walk = d.write("short.csv", csv + "1.5,0,0,-9.8029,0,0,0\n");  // the last row lacks its labels
  const auto s = pdr::test::run_pdrbench(d, {"walk", short_walk, "--format", yaml, "-a", "PYSHOE"});
  CHECK(s.exit_code == 2);
  CHECK_THAT(s.err, Catch::Contains(short_walk + ":302: expected 9 columns, found 7"));
  const auto dup = d.write("dup.yaml",
                           "header: true\ntime: {column: t}\naccel: {columns: [ax, ay, az], unit: m/s^2}\n"
                           "gyro: {columns: [gx, gy, gz], unit: rad/s}\nlabels: {zv: zv, zv: 9}\n");
  CHECK_THAT(error_of(pdr::test::slurp(dup)), Catch::Contains("my.yaml:5"));
  CHECK_THAT(
      error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"
               "labels: [8]\n"),
      Catch::Contains("my.yaml:4") && Catch::Contains("labels must be a map"));
}

TEST_CASE("walk --format: unknown names and bad description files exit 2 naming file:line",
          "[experiments][format_file]") {
  pdr::test::TempDir d;
  const auto csv = d.write("w.csv", "t,ax,ay,az,gx,gy,gz\n0,0,0,9.81,0,0,0\n");
  const auto bad = pdr::test::run_pdrbench(d, {"walk", csv, "--format", "nope"});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("unknown --format 'nope'"));
  const auto yaml = d.write(
      "f.yaml",
      "time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\nrate: 1\n");
  const auto r = pdr::test::run_pdrbench(d, {"walk", csv, "--format", yaml});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(yaml + ":4: unknown key 'rate'"));
}
