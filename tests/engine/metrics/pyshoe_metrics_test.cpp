// engine/pyshoe_metrics: PyShoe's alignment and ARMSE (docs/methods/pyshoe.md s6-s7) on hand-made cases.
#include "engine/metrics/pyshoe_metrics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pdr::engine;

namespace {
constexpr double kPi = 3.14159265358979323846;
Vec3 rotz(const Vec3& p, double a) {
  return {std::cos(a) * p.x() - std::sin(a) * p.y(), std::sin(a) * p.x() + std::cos(a) * p.y(), p.z()};
}
/// A walk along +x in steps of 0.25 m (exact in binary), then a turn to +y; z varies.
std::vector<Vec3> walk(std::size_t n) {
  std::vector<Vec3> p(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = 0.25 * static_cast<double>(k);
    p[k] = k < 20 ? Vec3(s, 0.0, 0.1 + 0.01 * static_cast<double>(k % 3))
                  : Vec3(4.75, s - 4.75, 0.1 + 0.01 * static_cast<double>(k % 3));
  }
  return p;
}
}  // namespace

TEST_CASE("pyshoe_align undoes a known heading and offset", "[engine][pyshoe_metrics]") {
  const auto truth = walk(400);
  std::vector<Vec3> est(truth.size());
  const double theta = 0.7;  // rad: the estimate is the truth turned by -0.7 rad and moved
  for (std::size_t k = 0; k < truth.size(); ++k) est[k] = rotz(truth[k] - truth[0], -theta) + Vec3(1.0, -2.0, 0.3);
  const auto a = pyshoe_align(est, truth);
  // cumulative x steps reach 1.0 m >= 0.8 m at sample 4; the index is the sample before (s6.3)
  CHECK(a.index == 3);
  CHECK_FALSE(a.fallback);
  CHECK(a.angle_rad == Approx(theta).margin(1e-12));
  for (std::size_t k = 0; k < truth.size(); ++k) REQUIRE((a.estimate[k] - a.truth[k]).norm() < 1e-12);
  CHECK(a.truth[5].x() == truth[5].x() - truth[0].x());
  // a mirrored heading turns the other way: the sign comes from the cross product (s6.5)
  std::vector<Vec3> est_ccw(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k) est_ccw[k] = rotz(truth[k], theta);
  CHECK(pyshoe_align(est_ccw, truth).angle_rad == Approx(-theta).margin(1e-12));
  const auto score = pyshoe_score(est, truth);
  CHECK(score.armse_2d_m < 1e-12);
  CHECK(score.armse_3d_m < 1e-12);
}

TEST_CASE("pyshoe_align falls back to index 300 and zeroes z there in both, in place", "[engine][pyshoe_metrics]") {
  std::vector<Vec3> est(400), truth(400);
  for (std::size_t k = 0; k < 400; ++k) {  // a small circle: never 0.8 m from the start
    const double t = 0.05 * static_cast<double>(k);
    est[k] = {0.3 * std::sin(t), 0.3 * (1.0 - std::cos(t)), 0.2};
    truth[k] = {0.3 * std::sin(t) + 5.0, 0.3 * (1.0 - std::cos(t)), 0.15 + 0.1};
  }
  est[0].z() = 0.0;
  const auto a = pyshoe_align(est, truth);
  CHECK(a.fallback);
  CHECK(a.index == 300);
  CHECK(a.estimate[300].z() == 0.0);
  CHECK(a.truth[300].z() == 0.0);
  CHECK(a.estimate[299].z() == 0.2);
  CHECK(a.truth[301].z() == 0.0);  // 0.25 - 0.25: relative to the first sample
  CHECK(est[300].z() == 0.2);      // the inputs are copies
  // 3-D error of 0.2 at every sample but 0 and 300: ARMSE_3D = 398/400 * 0.2/sqrt(3)
  CHECK(pyshoe_armse(a.estimate, a.truth, 3) == Approx(398.0 / 400.0 * 0.2 / std::sqrt(3.0)).epsilon(1e-12));
  CHECK(pyshoe_armse(a.estimate, a.truth, 2) < 1e-12);
}

TEST_CASE("pyshoe_armse is the mean per-sample RMS over D axes", "[engine][pyshoe_metrics]") {
  const std::vector<Vec3> zero(4, Vec3::Zero());
  const std::vector<Vec3> e{{0, 0, 0}, {3, 4, 12}, {3, 4, 12}, {3, 4, 12}};
  CHECK(pyshoe_armse(e, zero, 2) == Approx(0.75 * std::sqrt(25.0 / 2.0)).epsilon(1e-15));
  CHECK(pyshoe_armse(e, zero, 3) == Approx(0.75 * std::sqrt(169.0 / 3.0)).epsilon(1e-15));
}

TEST_CASE("round_mm rounds halves to even as numpy's round(x, 3)", "[engine][pyshoe_metrics]") {
  // numpy 1.24: np.round(x, 3) for each x
  CHECK(round_mm(0.0125) == 0.012);
  CHECK(round_mm(0.0135) == 0.014);
  CHECK(round_mm(0.0325) == 0.032);
  CHECK(round_mm(0.0295) == 0.03);
  CHECK(round_mm(0.029988271881262327) == 0.03);
}
