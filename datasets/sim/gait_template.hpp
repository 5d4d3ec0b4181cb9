#pragma once
// The median stride of the real walks as smooth functions of the stride phase u in [0, 1]:
// foot yaw, pitch and roll (ZYX, relative to foot-flat) and the stance point's progression.
// u = 0 is the foot flat after loading, the toe-off gyro-y peak is at u = 0.45,
// heel strike at about 0.83, and u = 1 the next foot flat. Each is a uniform cubic B-spline whose
// first and last three control points pin value, slope and curvature at the ends, so strides join
// with continuous rate and acceleration.
//
// Fitted (least squares, 40 segments) to the 166 straight strides of the 10 unclipped real walks
// (shared/datasets/iez, both IMUs): stride phase from the toe-off peak divided by the stride time,
// attitude by integrating the gyro in the levelled sensor frame from phase -0.45, the median over
// strides at each phase; third differences are penalised in the slow parts (u < 0.38, u > 0.88)
// so strides join without a jolt. Fit residuals are below 0.7 deg. The progression makes the specific force
// along the step and up (with the levers' part) match the real median stride's.
// The real foot is never quite still: between loading and heel-off it keeps rolling forward at
// 10-20 deg/s, which the detector still calls stance (docs/methods/simulator.md s1: foot-flat 0.42 s).
#include <algorithm>
#include <array>

#include "datasets/sim/jet.hpp"

namespace pdr::datasets::sim {

inline constexpr double kHeelOffPhase = 0.33;  ///< the rate passes the detector's 0.6 rad/s [stride fraction]

/// The real walks' box sat yawed on the foot, so the template's attitudes are about axes turned by
/// this much from the foot's; the simulated box's mean yaw is the same, so its levelled view of
/// a simulated stride is the template again [deg].
inline constexpr double kTemplateYawDeg = 9.0;

using BSpline40 = std::array<double, 43>;  ///< 40 uniform segments on [0, 1]

/// Value of a uniform cubic B-spline on [0, 1] at u (clamped), with u's derivatives.
template <std::size_t N>
Jet bspline(const std::array<double, N>& c, Jet u) {
  constexpr int n = static_cast<int>(N) - 3;  // segments
  const double x = std::clamp(u.v, 0.0, 1.0) * n;
  const int i = std::min(static_cast<int>(x), n - 1);
  const Jet s = u.v < 0.0 || u.v > 1.0 ? Jet{x - i} : static_cast<double>(n) * u - Jet{static_cast<double>(i)};
  const Jet s2 = s * s, s3 = s2 * s, r = Jet{1.0} - s;
  const auto k = static_cast<std::size_t>(i);
  return (1.0 / 6.0) * (c[k] * (r * r * r) + c[k + 1] * (3.0 * s3 - 6.0 * s2 + Jet{4.0}) +
                        c[k + 2] * (-3.0 * s3 + 3.0 * s2 + 3.0 * s + Jet{1.0}) + c[k + 3] * s3);
}

struct GaitTemplate {
  BSpline40 yaw_deg, pitch_deg, roll_deg;  ///< foot attitude relative to foot-flat [deg]
  BSpline40 progression;                   ///< stance point along the step, 0 -> 1 [1]
};
extern const GaitTemplate kRealGaitTemplate;

}  // namespace pdr::datasets::sim
