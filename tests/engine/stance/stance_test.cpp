#include "engine/stance/stance.hpp"

#include <catch2/catch.hpp>

#include "support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {
StanceSettings adaptive() {
  StanceSettings s = kDefaultStance;
  s.detector = StanceDetectorKind::kAdaptive;
  return s;
}
double agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.size(); ++k) same += a[k] == b[k];
  return static_cast<double>(same) / static_cast<double>(a.size());
}
/// `n` samples at 100 Hz turning at a constant `w` [rad/s] about z, the specific force 1 g up.
ImuSeries turning(std::size_t n, double w) {
  ImuSeries imu(n);
  for (std::size_t k = 0; k < n; ++k) {
    imu[k].t_s = 0.01 * static_cast<double>(k);
    imu[k].b_f = Vec3(0.0, 0.0, 9.81);
    imu[k].b_omega = Vec3(0.0, 0.0, k < n / 2 ? 0.0 : w);
  }
  return imu;
}
}  // namespace

TEST_CASE("adaptive detector: a foot at rest is stance throughout, with or without noise",
          "[engine][stance][adaptive]") {
  for (const double noise : {0.0, 0.02}) {  // m/s^2 (gyro: a tenth, rad/s)
    INFO("accelerometer noise " << noise << " m/s^2");
    const auto imu = pdr::test::make_rest(10.0, 0.2, noise, noise / 10.0);
    const auto out = detect(adaptive(), RunInput(imu), 0.01);
    REQUIRE(out.failure.empty());
    REQUIRE(out.stance.size() == imu.size());
    CHECK(std::count(out.stance.begin(), out.stance.end(), 1) == static_cast<std::ptrdiff_t>(imu.size()));
  }
}

TEST_CASE("adaptive detector: a simulated walk's true stance phases are recovered", "[engine][stance][adaptive]") {
  pdr::test::WalkSpec spec;
  spec.strides = 12;
  spec.noise_accel = 0.02;  // m/s^2, a consumer accelerometer's white noise at 100 Hz
  spec.noise_gyro = 0.002;  // rad/s
  const auto imu = pdr::test::make_straight_walk(spec);
  const auto truth = pdr::test::straight_walk_truth(spec);
  const auto out = detect(adaptive(), RunInput(imu), 0.01);
  REQUIRE(out.failure.empty());
  // SHOE's blocks of W = 5 samples blur each stance edge by up to one block (0.05 s of 1.3 s
  // strides, 2 edges: about 8% of the walking samples); the rest and stance plateaus are exact.
  CHECK(agreement(out.stance, truth.at_rest) >= 0.95);
  // every swing is seen: the walk's 12 swings are 12 runs of non-stance
  int swings = 0;
  for (std::size_t k = 1; k < out.stance.size(); ++k) swings += out.stance[k - 1] == 1 && out.stance[k] == 0;
  CHECK(swings == spec.strides);
}

TEST_CASE("adaptive detector: the decision does not depend on the statistic's unit scale",
          "[engine][stance][adaptive]") {
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.02;
  spec.noise_gyro = 0.002;
  const auto imu = pdr::test::make_straight_walk(spec);
  const auto base = detect(adaptive(), RunInput(imu), 0.01);
  auto scaled = adaptive();  // both noise sigmas x10: SHOE's statistic / 100, the same walk
  scaled.shoe_sigma_a *= 10.0;
  scaled.shoe_sigma_w *= 10.0;
  const auto other = detect(scaled, RunInput(imu), 0.01);
  REQUIRE(base.failure.empty());
  REQUIRE(other.failure.empty());
  CHECK(base.stance == other.stance);
  CHECK(std::count(base.stance.begin(), base.stance.end(), 0) > 0);
}

TEST_CASE("adaptive detector: a threshold it would not apply is an error, not ignored", "[engine][stance][adaptive]") {
  const auto imu = pdr::test::make_rest(2.0, 0.0, 0.0, 0.0);
  auto s = adaptive();
  s.threshold = 3e7;
  CHECK_THAT(detect(s, RunInput(imu), 0.01).failure,
             Catch::Matchers::Contains("does not apply to stance.detector=adaptive"));
}

TEST_CASE("detect gives the detector's statistic and the threshold it applied", "[engine][stance]") {
  const auto imu = turning(40, 0.5);
  StanceSettings s;
  REQUIRE(parse_parameter_text("ared", s.detector));
  s.lrt_window = 5;
  const auto out = detect(s, imu, 0.01);
  REQUIRE(out.failure.empty());
  REQUIRE(out.statistic.size() == imu.size());
  // ARED is the block mean of |w|^2 (docs/methods/pyshoe.md s5): 0 at rest, 0.25 rad^2/s^2 turning.
  CHECK(out.statistic.front() == 0.0);
  CHECK(out.statistic.back() == Approx(0.25).epsilon(1e-12));
  CHECK(out.threshold == kDefaultStanceThresholds[static_cast<std::size_t>(StanceDetectorKind::kAred)]);
  for (std::size_t k = 0; k < imu.size(); ++k) CHECK(out.stance[k] == (out.statistic[k] < out.threshold));
  s.threshold = 0.3;  // above 0.25: all at rest
  CHECK(detect(s, imu, 0.01).threshold == 0.3);
  CHECK(detect(s, imu, 0.01).stance == std::vector<std::uint8_t>(imu.size(), 1));
  // The paper's detector has three thresholds and a window pass, no single statistic.
  StanceSettings paper;
  const auto p = detect(paper, imu, 0.01);
  CHECK(p.statistic.empty());
  CHECK(p.stance.size() == imu.size());
}
