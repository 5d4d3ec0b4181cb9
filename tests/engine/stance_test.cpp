#include "engine/stance.hpp"

#include <catch2/catch.hpp>

using namespace pdr::engine;

namespace {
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
