#include "engine/metrics/trajectory_metrics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "engine/metrics/walk_metrics.hpp"

using namespace pdr::engine;

namespace {
Vec3 rot(const Vec3& p, double yaw) {
  return {std::cos(yaw) * p.x() - std::sin(yaw) * p.y(), std::sin(yaw) * p.x() + std::cos(yaw) * p.y(), p.z()};
}
}  // namespace

TEST_CASE("ATE is 0 for the estimate rotated about z and shifted", "[engine][trajectory_metrics]") {
  std::vector<Vec3> est, truth;
  for (int k = 0; k < 40; ++k) {
    const Vec3 p(0.1 * k, 0.5 * std::sin(0.3 * k), 0.02 * (k % 7));
    est.push_back(p);
    truth.push_back(rot(p, 0.7) + Vec3(3.0, -2.0, 1.0));
  }
  const auto a = absolute_trajectory_error(est, truth);
  CHECK(a.alignment.yaw_rad == Approx(0.7).epsilon(1e-12));
  CHECK(a.alignment.offset_m.x() == Approx(3.0));
  CHECK(a.alignment.offset_m.z() == Approx(1.0));
  CHECK(a.ate_2d_m == Approx(0.0).margin(1e-12));
  CHECK(a.ate_3d_m == Approx(0.0).margin(1e-12));
}

TEST_CASE("ATE by hand: a segment shorter than its truth, and a vertical offset that is removed",
          "[engine][trajectory_metrics]") {
  // est (-1,0), (1,0); truth (-1,0.5), (1,-0.5): the best rotation points the segment along the
  // truth, leaving each end |t| - |e| = sqrt(1.25) - 1 short; no scale is fitted.
  const std::vector<Vec3> est{{-1, 0, 0}, {1, 0, 0}}, truth{{-1, 0.5, 0}, {1, -0.5, 0}};
  const auto a = absolute_trajectory_error(est, truth);
  CHECK(a.alignment.yaw_rad == Approx(std::atan2(-1.0, 2.0)));
  CHECK(a.ate_2d_m == Approx(std::sqrt(1.25) - 1.0));
  CHECK(a.mean_2d_m == Approx(std::sqrt(1.25) - 1.0));
  // z 0 and 1 against 0 and 0: the mean shift goes, +-0.5 m stays in 3D only.
  const std::vector<Vec3> e2{{0, 0, 0}, {1, 0, 1}}, t2{{0, 0, 0}, {1, 0, 0}};
  const auto b = absolute_trajectory_error(e2, t2);
  CHECK(b.ate_2d_m == Approx(0.0).margin(1e-15));
  CHECK(b.ate_3d_m == Approx(0.5));
}

TEST_CASE("A loop that closes has 0 final displacement in 2D and 3D", "[engine][trajectory_metrics]") {
  const std::vector<Vec3> loop{{0, 0, 0}, {2, 0, 0.1}, {2, 3, 0.2}, {0, 3, 0.1}, {0, 0, 0}};
  const auto m = compute_metrics(loop, 10.0);
  CHECK(m.D_if == 0.0);
  CHECK(m.displacement_3d == 0.0);
  CHECK(m.D_E == Approx(10.0));
  const auto open = compute_metrics({{0, 0, 0}, {3, 4, 12}}, 5.0);
  CHECK(open.D_if == Approx(5.0));
  CHECK(open.displacement_3d == Approx(13.0));
}

TEST_CASE("Truth positions are interpolated linearly and held beyond their span", "[engine][trajectory_metrics]") {
  const auto p = interpolate_positions({0.0, 1.0, 2.0}, {{0, 0, 0}, {2, 4, 6}, {2, 4, 8}}, {-1.0, 0.25, 1.5, 3.0});
  REQUIRE(p.size() == 4);
  CHECK(p[0].isApprox(Vec3(0, 0, 0)));
  CHECK(p[1].isApprox(Vec3(0.5, 1.0, 1.5)));
  CHECK(p[2].isApprox(Vec3(2, 4, 7)));
  CHECK(p[3].isApprox(Vec3(2, 4, 8)));
}

TEST_CASE("gaitmap's score: the difference of the largest horizontal distances from the start",
          "[engine][trajectory_metrics]") {
  const std::vector<Vec3> est{{0, 0, 0}, {3, 4, 9}, {1, 0, 0}}, truth{{10, 10, 0}, {16, 10, 0}, {10, 10, 0}};
  CHECK(max_distance_from_start_error(est, truth) == Approx(1.0));  // |5 - 6|, z ignored
}

TEST_CASE("Footstep error by hand: phases counted from the start, heading aligned on stride 3",
          "[engine][trajectory_metrics]") {
  // 100 Hz; stance 0-9 at the origin, then stances at x = 1, 2, 3 m; a 1-sample flicker in the
  // first swing, 0.26 s from either stance (kept apart, then dropped: shorter than 0.05 s) and
  // a 0.06 s break inside stance 1 (merged: shorter than the 0.2 s a swing needs).
  const std::size_t n = 160;
  std::vector<double> t(n);
  std::vector<std::uint8_t> stance(n, 0);
  std::vector<Vec3> est(n, Vec3::Zero());
  for (std::size_t k = 0; k < n; ++k) t[k] = 0.01 * static_cast<double>(k);
  for (std::size_t k = 10; k < 70; ++k) est[k] = Vec3(0.015 * static_cast<double>(k - 10), 0.1, 0);
  const auto set = [&](std::size_t a, std::size_t b, double x) {
    for (std::size_t k = a; k <= b; ++k) stance[k] = 1, est[k] = Vec3(x, 0, 0);
  };
  set(0, 9, 0.0);
  stance[35] = 1;
  set(70, 74, 1.0);
  set(80, 84, 1.0);
  set(110, 115, 2.0);
  set(140, 147, 3.0);
  REQUIRE(stance_phases(stance, t).size() == 4);
  // Truth turned by 90 degrees, stride 2 off by 0.3 m sideways: after aligning stride 0 -> 3,
  // errors 0, 0, 0.3, 0.
  const std::vector<Vec3> truth{{0, 0, 0}, {0, 1, 0}, {0.3, 2, 0}, {0, 3, 0}};
  const auto r = footstep_error(est, stance, t, truth);
  CHECK(r.strides_expected == 3);
  CHECK(r.strides_found == 3);
  CHECK(r.strides_matched == 3);
  CHECK(r.mean_m == Approx(0.3 / 4.0));
  CHECK(r.rms_m == Approx(std::sqrt(0.09 / 4.0)));
  CHECK(r.last_m == Approx(0.0).margin(1e-12));
  // One truth stride more than the estimate found: compared on the first 3, reported as such.
  auto longer = truth;
  longer.push_back({0, 4, 0});
  const auto l = footstep_error(est, stance, t, longer);
  CHECK(l.strides_expected == 4);
  CHECK(l.strides_matched == 3);
  CHECK_FALSE(l.all_matched());
  CHECK(l.mean_m == Approx(r.mean_m));
}
