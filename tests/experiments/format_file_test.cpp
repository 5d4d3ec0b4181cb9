#include "experiments/format_file.hpp"

#include <catch2/catch.hpp>

#include "datasets/input_error.hpp"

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
)", "dir/logger.yaml");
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
  const std::string base = "time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n";
  CHECK(error_of(base).empty());
  CHECK_THAT(error_of(base + "colour: red\n"), Catch::Contains("my.yaml:4") && Catch::Contains("unknown key 'colour'"));
  CHECK_THAT(error_of("time: {column: 1, units: s}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:1") && Catch::Contains("unknown key 'units'"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: g}\n"),
             Catch::Contains("my.yaml:3") && Catch::Contains("unknown unit 'g'"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("3 columns"));
  CHECK_THAT(error_of("time: {column: 0}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:1") && Catch::Contains("start at 1"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: g, signs: [1, 2, 1]}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("1 or -1"));
  CHECK_THAT(error_of("time: {column: 1}\naccel: {columns: [2, 3, 4], unit: counts, range: 4}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
             Catch::Contains("my.yaml:2") && Catch::Contains("0..3"));
  CHECK_THAT(error_of("time: {column: t}\naccel: {columns: [2, 3, 4], unit: g}\ngyro: {columns: [5, 6, 7], unit: rad/s}\n"),
             Catch::Contains("no header"));
  CHECK_THAT(error_of(base + "delimiter: ab\n"), Catch::Contains("my.yaml:4") && Catch::Contains("one character"));
  CHECK_THAT(error_of("time: [1\n"), Catch::Contains("my.yaml:"));
  CHECK_THAT(error_of("accel: {columns: [2, 3, 4], unit: g}\n"), Catch::Contains("missing time"));
}
