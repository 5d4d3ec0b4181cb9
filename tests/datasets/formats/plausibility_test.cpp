// datasets/plausibility: a wrong unit or an empty accelerometer is named with its figure, and
// no shipped recording (six datasets, both IMUs or feet) raises a finding.
#include "datasets/formats/plausibility.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <regex>

#include "datasets/formats/loader.hpp"
#include "tests/support/shared_data.hpp"

using namespace pdr::datasets;
using Catch::Matchers::Contains;
using pdr::engine::ImuSample;
using pdr::engine::ImuSeries;

namespace {

// 1 s at rest (z up, 9.81 m/s^2), then 2 s of a foot swinging: |f| up to 9.81 + 20 m/s^2 and
// a rate of 6 rad/s peak, at 100 Hz; `accel_scale` and `gyro_scale` mimic a unit mistake.
ImuSeries walk(double accel_scale = 1.0, double gyro_scale = 1.0) {
  ImuSeries s(300);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    const double swing = t < 1.0 ? 0.0 : std::sin(M_PI * (t - 1.0));  // one hump, 0 at both ends
    s[k].t_s = t;
    s[k].b_f = accel_scale * pdr::engine::Vec3(20.0 * swing * swing, 0.0, 9.81);
    s[k].b_omega = gyro_scale * pdr::engine::Vec3(0.0, 6.0 * swing, 0.0);
  }
  return s;
}

}  // namespace

TEST_CASE("plausibility: a walk in SI units gives its figures and no finding", "[datasets][plausibility]") {
  const auto p = assess_plausibility(walk());
  CHECK(p.rest_accel_mps2 == Approx(9.81).epsilon(1e-12));
  CHECK(p.peak_gyro_radps == Approx(6.0).epsilon(1e-3));
  CHECK(p.max_accel_mps2 == Approx(std::hypot(20.0, 9.81)).epsilon(1e-3));
  CHECK(p.warnings.empty());
  CHECK(p.error.empty());
}

TEST_CASE("plausibility: unit mistakes are warnings naming the figure and the likely cause",
          "[datasets][plausibility][bad_input]") {
  // deg/s read as rad/s: 6 rad/s = 344 deg/s.
  auto p = assess_plausibility(walk(1.0, 180.0 / M_PI));
  REQUIRE(p.warnings.size() == 1);
  CHECK_THAT(p.warnings[0], Contains("gyro peaks 344 rad/s") && Contains("deg/s given as rad/s?"));
  // g read as m/s^2: rest 1.00.
  p = assess_plausibility(walk(1.0 / 9.81));
  REQUIRE(p.warnings.size() == 1);
  CHECK_THAT(p.warnings[0], Contains("reads 1.00 m/s^2 at rest") && Contains("g given as m/s^2?"));
  // m/s^2 scaled by g once more: rest 96.
  p = assess_plausibility(walk(9.81));
  REQUIRE(!p.warnings.empty());
  CHECK_THAT(p.warnings[0], Contains("reads 96.24 m/s^2 at rest") && Contains("m/s^2 given as g (scaled by g twice)?"));
  // Raw counts (16384 per g) as m/s^2.
  p = assess_plausibility(walk(16384.0 / 9.81));
  CHECK_THAT(p.warnings[0], Contains("reads 16384 m/s^2 at rest") && Contains("raw counts"));
  // A rate scaled down by 57.3 while the foot moves: 6 rad/s -> 0.105.
  p = assess_plausibility(walk(1.0, M_PI / 180.0));
  REQUIRE(p.warnings.size() == 1);
  CHECK_THAT(p.warnings[0], Contains("gyro peaks 0.105 rad/s while the foot moves"));
  // Just inside the bounds: 15 % off g, 40 rad/s.
  CHECK(assess_plausibility(walk(1.14)).warnings.empty());
  CHECK(assess_plausibility(walk(1.0, 39.0 / 6.0)).warnings.empty());
  CHECK(assess_plausibility(walk(1.16)).warnings.size() == 1);
}

TEST_CASE("plausibility: an all-zero accelerometer is an error, a still foot is not",
          "[datasets][plausibility][bad_input]") {
  ImuSeries zero(400);
  for (std::size_t k = 0; k < zero.size(); ++k) zero[k].t_s = 0.01 * static_cast<double>(k);
  const auto p = assess_plausibility(zero);
  CHECK_THAT(p.error, Contains("no gravity in the accelerometer: |f| is at most 0 m/s^2 in every sample"));
  ImuSeries still = zero;
  for (auto& s : still) s.b_f = {0.0, 0.0, 9.81};
  const auto q = assess_plausibility(still);
  CHECK(q.error.empty());
  CHECK(q.warnings.empty());  // no motion: a gyro at 0 is no finding
}

TEST_CASE("plausibility: no shipped recording raises a finding", "[datasets][plausibility][shared]") {
  struct Folder {
    const char* name;
    FileFormat format;
    const char* pattern;
    std::vector<int> imus;
  };
  const std::vector<Folder> folders = {
      {"iez", FileFormat::kIez, "conf-.*\\.csv", {1, 2}},
      {"xio", FileFormat::kXio, ".*_walk\\.csv", {1}},
      {"gdin", FileFormat::kGdin, "SensorConnectData_[0-9]+\\.csv", {1}},
      {"gaitmap", FileFormat::kGaitmap, "imu_sample\\.csv", {1, 2}},
      {"fgo", FileFormat::kFgo, "imuMeas(Left|Right)\\.csv", {1}},
      {"pyshoe-vicon", FileFormat::kPyshoeVicon, ".*\\.mat", {1}},
  };
  std::size_t recordings = 0;
  for (const auto& f : folders) {
    const auto dir = pdr::test::shared_file("datasets/" + std::string(f.name));
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (!std::regex_match(e.path().filename().string(), std::regex(f.pattern))) continue;
      for (int imu : f.imus) {
        LoadOptions o;
        o.format = f.format;
        o.imu = imu;
        const auto rec = load_recording(e.path().string(), o);
        const auto p = assess_plausibility(rec.samples);
        INFO(rec.id << ": rest " << p.rest_accel_mps2 << " m/s^2, gyro peak " << p.peak_gyro_radps << " rad/s");
        CHECK(p.warnings.empty());
        CHECK(p.error.empty());
        ++recordings;
      }
    }
  }
  CHECK(recordings == 14 * 2 + 2 + 13 + 2 + 2 + 56);
}
