#include "datasets/formats/csv_format.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "datasets/formats/csv_text.hpp"
#include "datasets/formats/iez_csv.hpp"
#include "datasets/input_error.hpp"
#include "datasets/formats/loader.hpp"
#include "engine/ins/mpu6050.hpp"
#include "support/shared_data.hpp"

using namespace pdr::datasets;
namespace engine = pdr::engine;

namespace {
/// The InputError's line for reading `text`, 0 when nothing was thrown.
std::size_t error_line(std::string_view text, const CsvFormat& f, std::string* message = nullptr) {
  try {
    read_csv(text, "f.csv", f, engine::RangeConfig{3, 3});
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.line();
  }
  return 0;
}
}  // namespace

TEST_CASE("iez format converts counts exactly as the engine and counts clipping", "[datasets][csv_format]") {
  const std::string text =
      "1000,16384,-16384,32767,131,-131,-32768,1,2,3,4,5,6\r\n\r\n1010,0,0,2048,0,0,0,7,8,9,10,11,12\r\n";
  const engine::RangeConfig c{0, 0};
  const auto r1 = read_csv(text, "conf-0000-x.csv", iez_format(1), c);
  REQUIRE(r1.samples.size() == 2);
  CHECK(r1.id == "conf-0000-x.csv#imu1");
  CHECK(r1.samples[0].t_s == 1000.0 * 1e-3);
  CHECK(r1.samples[1].t_s == 1010.0 * 1e-3);
  CHECK(r1.samples[0].b_f.x() == engine::accel_counts_to_mps2(16384, 0));
  CHECK(r1.samples[0].b_f.x() == 9.81);
  CHECK(r1.samples[0].b_f.y() == -9.81);
  CHECK(r1.samples[0].b_omega.x() == engine::gyro_counts_to_radps(131, 0));
  CHECK(r1.clipped.accel_axis == std::array<std::size_t, 3>{0, 0, 1});
  CHECK(r1.clipped.gyro_axis == std::array<std::size_t, 3>{0, 0, 1});
  CHECK(r1.clipped.accel_samples == 1);
  CHECK(r1.clipped.gyro_samples == 1);
  const auto r2 = read_csv(text, "conf-0000-x.csv", iez_format(2), c);
  CHECK(r2.imu == 2);
  CHECK(r2.samples[1].b_f.x() == engine::accel_counts_to_mps2(7, 0));
  CHECK(r2.samples[1].b_omega.z() == engine::gyro_counts_to_radps(12, 0));
  CHECK(r2.clipped.accel_samples == 0);
}

TEST_CASE("iez format agrees bit for bit with the rows-of-counts path on a real walk",
          "[datasets][csv_format][shared]") {
  const auto path = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto text = read_text_file(path);
  const auto rows = parse_iez_csv(text, path);
  for (int imu : {1, 2}) {
    const auto a = read_csv(text, path, iez_format(imu), engine::RangeConfig{3, 3});
    const auto b = to_recording(rows, imu, engine::RangeConfig{3, 3}, path);
    REQUIRE(a.samples.size() == b.samples.size());
    for (std::size_t k = 0; k < a.samples.size(); ++k) {
      REQUIRE(a.samples[k].t_s == b.samples[k].t_s);
      REQUIRE(a.samples[k].b_f == b.samples[k].b_f);
      REQUIRE(a.samples[k].b_omega == b.samples[k].b_omega);
    }
    CHECK(a.id == b.id);
    CHECK(a.clipped.accel_samples == b.clipped.accel_samples);
  }
}

TEST_CASE("x-io format: header names, deg/s and g", "[datasets][csv_format]") {
  const std::string text =
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),Accelerometer Y (g),"
      "Accelerometer Z (g)\n0,180,-90,0,1,0.5,-2\n0.0025,0,0,0,0,0,1\n";
  const auto r = read_csv(text, "walk.csv", xio_format());
  REQUIRE(r.samples.size() == 2);
  CHECK(r.id == "walk.csv");
  CHECK(r.samples[1].t_s == 0.0025);
  CHECK(r.samples[0].b_omega.x() == Approx(engine::kPi).epsilon(1e-15));
  CHECK(r.samples[0].b_omega.y() == Approx(-engine::kPi / 2).epsilon(1e-15));
  CHECK(r.samples[0].b_f.x() == 9.81);
  CHECK(r.samples[0].b_f.y() == 0.5 * 9.81);
  CHECK(r.samples[0].b_f.z() == -2 * 9.81);
  CHECK(detect_format(text, 1).name == "xio");
}

TEST_CASE("a described layout: skipped lines, delimiter, order, signs, time units", "[datasets][csv_format]") {
  CsvFormat f;
  f.name = "mine";
  f.delimiter = ';';
  f.skip_lines = 1;
  f.time = {"", 7, 1.0};
  f.time_unit = TimeUnit::kMicroseconds;
  f.accel = {{Column{"", 3, -1.0}, Column{"", 1, 1.0}, Column{"", 2, 1.0}}, SensorUnit::kMps2, std::nullopt};
  f.gyro = {{Column{"", 4, 1.0}, Column{"", 5, 1.0}, Column{"", 6, -1.0}}, SensorUnit::kRadps, std::nullopt};
  const auto r = read_csv("logger v2\n1;2;3;0.1;0.2;0.3;2500\n", "m.csv", f);
  REQUIRE(r.samples.size() == 1);
  CHECK(r.samples[0].t_s == 2500 * 1e-6);
  CHECK(r.samples[0].b_f == engine::Vec3(-3, 1, 2));
  CHECK(r.samples[0].b_omega == engine::Vec3(0.1, 0.2, -0.3));
  f.time_unit = TimeUnit::kMilliseconds;
  CHECK(read_csv("x\n1;2;3;0.1;0.2;0.3;2500\n", "m.csv", f).samples[0].t_s == 2.5);
  f.accel.unit = SensorUnit::kCounts;
  f.accel.range = 1;  // +-4 g: 8192 LSB/g
  const auto c = read_csv("x\n8192;0;-32768;0;0;0;0\n", "m.csv", f);
  CHECK(c.samples[0].b_f.y() == 9.81);
  CHECK(c.samples[0].b_f.x() == 32768.0 / 8192.0 * 9.81);  // sign -1 on a saturated -32768
  CHECK(c.clipped.accel_axis == std::array<std::size_t, 3>{1, 0, 0});
}

TEST_CASE("SI format: header in any order, extra columns ignored", "[datasets][csv_format]") {
  const auto r = read_csv("note,gz,gy,gx,az,ay,ax,t\nx,6,5,4,3,2,1,0.5\n", "si.csv", si_format());
  CHECK(r.samples[0].t_s == 0.5);
  CHECK(r.samples[0].b_f == engine::Vec3(1, 2, 3));
  CHECK(r.samples[0].b_omega == engine::Vec3(4, 5, 6));
  CHECK(detect_format("note,gz,gy,gx,az,ay,ax,t\n", 1).name == "si");
  CHECK(detect_format("1000,1,2\n", 2).name == "iez");
  CHECK(detect_format("1000,1,2\n", 2).imu == 2);
}

TEST_CASE("bad rows fail with file and line", "[datasets][csv_format]") {
  std::string msg;
  const auto iez = iez_format(1);
  CHECK(error_line("1,2,3,4,5,6,7,8,9,10,11,12,13\n\n1,2,3\n", iez, &msg) == 3);
  CHECK_THAT(msg, Catch::Contains("f.csv:3") && Catch::Contains("expected 13 columns, found 3"));
  CHECK(error_line("1,2,3,4,5,6,7,8,9,10,11,12,13\n1,2,40000,4,5,6,7,8,9,10,11,12,13\n", iez, &msg) == 2);
  CHECK_THAT(msg, Catch::Contains("int16"));
  CHECK(error_line("1,2,3.5,4,5,6,7,8,9,10,11,12,13\n", iez, &msg) == 1);
  CHECK_THAT(msg, Catch::Contains("accel y (column 3)"));
  const auto xio = xio_format();
  CHECK(error_line("Time (s),Gyroscope X (deg/s)\n0,1\n", xio, &msg) == 1);
  CHECK_THAT(msg, Catch::Contains("header lacks column 'Accelerometer X (g)'"));
  const std::string head =
      "Time (s),Gyroscope X (deg/s),Gyroscope Y (deg/s),Gyroscope Z (deg/s),Accelerometer X (g),"
      "Accelerometer Y (g),Accelerometer Z (g)\n";
  CHECK(error_line(head + "0,1,2,3,4,5,6\n0.1,1,2,nan,4,5,6\n", xio, &msg) == 3);
  CHECK_THAT(msg, Catch::Contains("not finite"));
  CHECK(error_line(head, xio, &msg) == 0);
  CHECK_THAT(msg, Catch::Contains("header only"));
  CHECK(error_line("", xio, &msg) == 0);
  CHECK_THAT(msg, Catch::Contains("empty file"));
  CHECK_THROWS_AS(read_csv("1,2,3,4,5,6,7,8,9,10,11,12,13\n", "f.csv", iez),
                  InputError);  // counts need a configuration
}

TEST_CASE(
    "stance label columns: 0/1 per row into Recording::labels, any other value or a missing field names file:line",
    "[datasets][csv_format]") {
  auto f = si_format();
  f.labels = {{"zv_foot", column_named("zv")}, {"by_number", Column{"", 1, 1.0}}};
  const std::string head = "zv,t,ax,ay,az,gx,gy,gz\n";
  const auto r = read_csv(head + "1,0,0,0,9.8,0,0,0\n0,0.01,0,0,9.8,0,0,0\n\n1,0.02,0,0,9.8,0,0,0\n", "l.csv", f);
  REQUIRE(r.samples.size() == 3);
  CHECK(r.labels.at("zv_foot") == std::vector<std::uint8_t>{1, 0, 1});
  CHECK(r.labels.at("by_number") == std::vector<std::uint8_t>{1, 0, 1});
  std::string msg;
  CHECK(error_line(head + "1,0,0,0,9.8,0,0,0\n2,0.01,0,0,9.8,0,0,0\n", f, &msg) == 3);
  CHECK_THAT(msg, Catch::Contains("f.csv:3") &&
                      Catch::Contains("stance labels 'zv_foot' (column 'zv') must be 0 or 1") &&
                      Catch::Contains("got 2"));
  CHECK(error_line(head + "-1,0,0,0,9.8,0,0,0\n", f, &msg) == 2);
  CHECK_THAT(msg, Catch::Contains("got -1"));
  CHECK(error_line(head + "0.5,0,0,0,9.8,0,0,0\n", f, &msg) == 2);
  CHECK_THAT(msg, Catch::Contains("not an integer for stance labels 'zv_foot'"));
  CHECK(error_line(head + "1,0,0,0,9.8,0,0,0\n,0.01,0,0,9.8,0,0,0\n", f, &msg) == 3);  // a row without its label
  CHECK_THAT(msg, Catch::Contains("empty field for stance labels 'zv_foot'"));
  CHECK(error_line("t,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n", f, &msg) == 1);
  CHECK_THAT(msg, Catch::Contains("header lacks column 'zv'"));
  auto n = iez_format(1);  // numbered columns: a row too short for the label column
  n.columns = 0;
  n.labels = {{"zv", Column{"", 14, 1.0}}};
  CHECK(error_line("1,2,3,4,5,6,7,8,9,10,11,12,13,1\n1,2,3,4,5,6,7,8,9,10,11,12,13\n", n, &msg) == 2);
  CHECK_THAT(msg, Catch::Contains("expected at least 14 columns, found 13"));
}

TEST_CASE("inconsistent descriptions are rejected", "[datasets][csv_format]") {
  auto f = xio_format();
  f.header = false;
  CHECK_THAT(format_problem(f), Catch::Contains("no header"));
  f = iez_format(1);
  f.accel.axes[0].number = 14;
  CHECK_THAT(format_problem(f), Catch::Contains("beyond the 13 columns"));
  f = iez_format(1);
  f.gyro.unit = SensorUnit::kG;
  CHECK_THAT(format_problem(f), Catch::Contains("gyro: unit"));
  f = si_format();
  f.accel.range = 2;
  CHECK_THAT(format_problem(f), Catch::Contains("counts only"));
  f = si_format();
  f.labels = {{"zv", column_named("zv")}, {"zv", column_named("zv2")}};
  CHECK_THAT(format_problem(f), Catch::Contains("'zv' are given twice"));
  f.labels = {{"", column_named("zv")}};
  CHECK_THAT(format_problem(f), Catch::Contains("needs a name"));
  f = iez_format(1);
  f.labels = {{"zv", column_named("zv")}};
  CHECK_THAT(format_problem(f), Catch::Contains("stance labels 'zv' names column 'zv' but the format has no header"));
  CHECK(format_problem(iez_format(2)).empty());
  CHECK(format_problem(xio_format()).empty());
  CHECK(format_problem(si_format()).empty());
}

TEST_CASE("A format's step, timestamps and alignment become the recording's facts", "[datasets][csv]") {
  const auto xio = recording_facts(xio_format());
  REQUIRE(xio.nominal_dt_s);
  CHECK(*xio.nominal_dt_s == 0.0025);  // its settings' dt, the 400 Hz of the NGIMU
  CHECK(xio.use_timestamps == std::optional<bool>(true));
  CHECK(xio.alignment_seconds == std::optional<double>(2.0));
  const auto iez = recording_facts(iez_format(1));  // no settings: the nominal rate's step, nothing else said
  CHECK(iez.nominal_dt_s == std::optional<double>(1.0 / 100.0));
  CHECK_FALSE(iez.use_timestamps);
  CHECK_FALSE(iez.alignment_seconds);
  CsvFormat bad = si_format();
  bad.name = "mine";
  bad.algorithm_settings = {{"time.use_timestamps", "yes"}};
  CHECK_THROWS_WITH(recording_facts(bad),
                    Catch::Contains("format mine: time.use_timestamps needs true or false, got 'yes'"));
  bad.algorithm_settings = {{"dt", "0"}};
  CHECK_THROWS_WITH(recording_facts(bad), Catch::Contains("dt needs a step > 0 s"));
}
