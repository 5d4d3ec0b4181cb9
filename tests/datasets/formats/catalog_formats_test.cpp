#include "datasets/formats/catalog_formats.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <variant>

#include "datasets/input_error.hpp"
#include "datasets/formats/loader.hpp"
#include "support/shared_data.hpp"

using namespace pdr::datasets;
using pdr::test::shared_file;

// Reference values below were read with pandas 1.5 (Debian /usr/bin/python3), e.g.
// pd.read_csv('gaitmap/imu_sample.csv', header=[0, 1], index_col=0)['right_sensor'].iloc[500].

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;

LoadedRecording load(const std::string& rel, FileFormat f, int imu = 1) {
  LoadOptions o;
  o.format = f;
  o.imu = imu;
  return load_with_format(shared_file(rel), o);
}

/// A scratch folder holding the named files (removed on destruction).
struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& name) : dir(std::filesystem::temp_directory_path() / ("pdr_field_" + name)) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};
}  // namespace

TEST_CASE("gdin layout A: g scaled by the owners' 9.8029, z down turned up, footsteps beside",
          "[datasets][field][shared]") {
  const auto l = load("datasets/gdin/SensorConnectData_31.csv", FileFormat::kGdin);
  const auto& r = l.recording;
  CHECK(l.format.name == "gdin (layout A)");
  REQUIRE(r.samples.size() == 8549);  // pandas: len = 8549
  // pandas row 100: Time 0.499998987, accel 0.582190931 0.15594855 -0.799907982 g, gyro
  // 0.00324982 0.000886223 0.008159044 rad/s; y and z negated.
  const auto& s = r.samples[100];
  CHECK(s.t_s == Approx(0.499998987));
  CHECK(s.b_f.x() == Approx(0.582190931 * 9.8029));
  CHECK(s.b_f.y() == Approx(-0.15594855 * 9.8029));
  CHECK(s.b_f.z() == Approx(0.799907982 * 9.8029));
  CHECK(s.b_omega.x() == Approx(0.00324982));
  CHECK(s.b_omega.z() == Approx(-0.008159044));
  const auto* t = std::get_if<FootstepTruth>(&r.truth);
  REQUIRE(t);
  REQUIRE(t->stride.size() == 34);  // strides 0..33
  CHECK(t->pos_m.back().x() == Approx(15.015));
  CHECK(t->pos_m.back().y() == Approx(-0.037));
  CHECK(r.true_length_m == Approx(47.8546794735777));  // numpy: sum of GCP-to-GCP distances (README 47.855)
  CHECK(l.format.algorithm_settings.front().second == "0.005");
}

TEST_CASE("gdin layout B is recognised by its header: m/s^2 at 250 Hz", "[datasets][field][shared]") {
  const auto l = load("datasets/gdin/SensorConnectData_45.csv", FileFormat::kGdin);
  CHECK(l.format.name == "gdin (layout B)");
  REQUIRE(l.recording.samples.size() == 22751);
  // pandas row 100: -6.124773979 -3.060649157 -7.046947956 m/s^2, 0.013550642 -0.011450609 -0.003414121 rad/s
  const auto& s = l.recording.samples[100];
  CHECK(s.b_f.x() == Approx(-6.124773979));
  CHECK(s.b_f.y() == Approx(3.060649157));
  CHECK(s.b_f.z() == Approx(7.046947956));
  CHECK(s.b_omega.y() == Approx(0.011450609));
  CHECK(l.format.nominal_rate_hz == 250.0);
}

TEST_CASE("gaitmap: two header rows, one foot by --imu, toe marker in metres", "[datasets][field][shared]") {
  const auto l = load("datasets/gaitmap/imu_sample.csv", FileFormat::kGaitmap, 2);
  const auto& r = l.recording;
  REQUIRE(r.samples.size() == 7928);
  CHECK(r.id == "imu_sample.csv#right");
  // pandas right_sensor row 500: acc 4.678757534845024 1.3185202192247278 6.104547169855317,
  // gyr 43.88184951439236 -318.444623755299 -81.48775275431214 deg/s
  const auto& s = r.samples[500];
  CHECK(s.t_s == Approx(500 / 204.8));
  CHECK(s.b_f.x() == Approx(4.678757534845024));
  CHECK(s.b_f.z() == Approx(6.104547169855317));
  CHECK(s.b_omega.y() == Approx(-318.444623755299 * kDeg));
  CHECK(s.b_omega.z() == Approx(-81.48775275431214 * kDeg));
  const auto left = load("datasets/gaitmap/imu_sample.csv", FileFormat::kGaitmap, 1);
  const auto* t = std::get_if<TrajectoryTruth>(&left.recording.truth);
  REQUIRE(t);
  REQUIRE(t->pos_m.size() == 3870);
  // pandas mocap L_TOE row 1000: 21729.951171875 10564.6943359375 53.00661849975586 mm
  CHECK(t->t_s[1000] == Approx(10.0));
  CHECK(t->pos_m[1000].x() == Approx(21.729951171875));
  CHECK(t->pos_m[1000].z() == Approx(0.05300661849975586));
  CHECK_FALSE(t->per_imu_sample);
}

TEST_CASE("fgo: one file per foot, per-sample truth turned from z down to z up", "[datasets][field][shared]") {
  const auto l = load("datasets/fgo/imuMeasRight.csv", FileFormat::kFgo);
  const auto& r = l.recording;
  REQUIRE(r.samples.size() == 7201);
  // pandas row 3000: -1.26979827880859 0.713289439678192 15.9201593399048 m/s^2,
  // 0.28855170647635 0.292059289369066 -0.0960544531109224 rad/s
  CHECK(r.samples[3000].t_s == Approx(50.0));
  CHECK(r.samples[3000].b_f.z() == Approx(15.9201593399048));
  CHECK(r.samples[3000].b_omega.z() == Approx(-0.0960544531109224));
  const auto* t = std::get_if<TrajectoryTruth>(&r.truth);
  REQUIRE(t);
  CHECK(t->per_imu_sample);
  // pandas positionGt row 3000: pos_right 4.575647461 -0.287995728 -0.063829655 (z down)
  CHECK(t->pos_m[3000].x() == Approx(4.575647461));
  CHECK(t->pos_m[3000].y() == Approx(0.287995728));
  CHECK(t->pos_m[3000].z() == Approx(0.063829655));
}

TEST_CASE("Field bad input: a gap in the stride numbers names file and line", "[datasets][field]") {
  Scratch s("gap");
  const auto path = s.write("w.gcp.csv", "stride,x_m,y_m,valid\n0,0,0,1\n1,0.6,0,1\n3,2.2,0,1\n");
  try {
    read_gcp_csv(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 4);
    CHECK(std::string(e.what()).find("stride 3 where stride 2 was expected") != std::string::npos);
  }
  const auto bad = s.write("v.gcp.csv", "stride,x_m,y_m,valid\n0,0,nan,1\n");
  CHECK_THROWS_WITH(read_gcp_csv(bad), Catch::Contains("v.gcp.csv:2") && Catch::Contains("not finite"));
  const auto cols = s.write("c.gcp.csv", "stride,x_m,valid\n0,0,1\n");
  CHECK_THROWS_WITH(read_gcp_csv(cols), Catch::Contains("c.gcp.csv:1") && Catch::Contains("header lacks column 'y_m'"));
}

TEST_CASE("Field bad input: truth shorter than the IMU series, a header of neither gdin layout", "[datasets][field]") {
  Scratch s("short");
  std::string imu = "time_index,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z,is_zero_vel\n";
  std::string gt = "time_index,pos_left_x,pos_left_y,pos_left_z,pos_right_x,pos_right_y,pos_right_z\n";
  for (int k = 0; k < 10; ++k) {
    imu += std::to_string(k) + ",0,0,9.8,0,0,0,1\n";
    if (k < 8) gt += std::to_string(k) + ",0,0,0,0,0,0\n";
  }
  const auto path = s.write("imuMeasLeft.csv", imu);
  s.write("positionGt.csv", gt);
  LoadOptions o;
  o.format = FileFormat::kFgo;
  CHECK_THROWS_WITH(load_with_format(path, o),
                    Catch::Contains("positionGt.csv") && Catch::Contains("8 rows, fewer than the 10"));
  const auto unnamed = s.write("imu.csv", imu);
  CHECK_THROWS_WITH(load_with_format(unnamed, o), Catch::Contains("imu.csv: an fgo IMU file names its foot"));
  TrajectoryTruth t;
  t.t_s = {0.0, 0.01, 0.02};
  t.pos_m.assign(3, pdr::engine::Vec3::Zero());
  CHECK_NOTHROW(check_truth_covers(t, 0.04, "m.csv"));  // within two truth periods
  CHECK_THROWS_WITH(check_truth_covers(t, 0.05, "m.csv"), Catch::Contains("ends at 0.020 s"));
  CHECK_THROWS_WITH(gdin_format("Time,a,b\n0,1,2\n", "x.csv"), Catch::Contains("x.csv:1: not a gdin header"));
  const auto nogcp = s.write(
      "SensorConnectData_99.csv",
      "Time,d:scaledAccelX,d:scaledAccelY,d:scaledAccelZ,d:scaledGyroX,d:scaledGyroY,d:scaledGyroZ\n0,0,0,-1,0,0,0\n");
  o.format = FileFormat::kGdin;
  CHECK_THROWS_WITH(load_with_format(nogcp, o), Catch::Contains("SensorConnectData_99.gcp.csv does not exist"));
}

TEST_CASE("Field bad input: a gaitmap file without the foot's columns names the header line", "[datasets][field]") {
  Scratch s("gaitmap");
  const auto path = s.write("imu_sample.csv",
                            "sensor,right_sensor,right_sensor,right_sensor,right_sensor,right_sensor,right_sensor\n"
                            "axis,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n0,0,0,9.8,0,0,0\n");
  s.write("mocap_sample.csv", ",L_TOE,L_TOE,L_TOE\n,x,y,z\n0,1,2,3\n");
  LoadOptions o;
  o.format = FileFormat::kGaitmap;
  CHECK_THROWS_WITH(load_with_format(path, o),
                    Catch::Contains("imu_sample.csv:2") && Catch::Contains("left_sensor/acc_x"));
}
