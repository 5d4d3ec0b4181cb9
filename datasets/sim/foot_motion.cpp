#include "datasets/sim/foot_motion.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "datasets/sim/gait_template.hpp"
#include "datasets/sim/jet.hpp"
#include "engine/ins/mpu6050.hpp"

namespace pdr::datasets::sim {

namespace {

using engine::Mat3;
using engine::Vec3;

/// u^a (1-u)^b on a window [u0, u1] of the stride fraction: a bump (peak 1) and its
/// normalised integral (a smooth step 0 -> 1). a, b >= 2 keep position C2 (theta'' enters
/// the acceleration through the lever arm).
class BetaShape {
 public:
  constexpr BetaShape(int a, int b, double u0, double u1) : u0_(u0), u1_(u1), n_(a + b + 1) {
    // u^a (1-u)^b = sum_j C(b, j) (-1)^j u^(a+j)
    double binom = 1.0;
    for (int j = 0; j <= b; ++j) {
      const double c = (j % 2 == 0 ? 1.0 : -1.0) * binom;
      bump_[static_cast<std::size_t>(a + j)] = c;
      step_[static_cast<std::size_t>(a + j + 1)] = c / (a + j + 1);
      binom = binom * (b - j) / (j + 1);
    }
    const double us = static_cast<double>(a) / (a + b);
    const double peak = horner(bump_, us), total = horner(step_, 1.0);
    for (auto& c : bump_) c /= peak;
    for (auto& c : step_) c /= total;
    for (std::size_t j = 0; j + 1 < ramp_.size(); ++j) ramp_[j + 1] = step_[j] / static_cast<double>(j + 1);
    ramp_end_ = horner(ramp_, 1.0);
  }
  /// Bump of peak 1 at fraction tau (zero outside the window).
  Jet bump(Jet tau) const {
    const Jet u = window(tau);
    if (u.v <= 0.0 || u.v >= 1.0) return Jet{};
    return horner(bump_, u);
  }
  /// Smooth step 0 -> 1 across the window.
  Jet step(Jet tau) const {
    const Jet u = window(tau);
    if (u.v <= 0.0) return Jet{};
    if (u.v >= 1.0) return Jet{1.0};
    return horner(step_, u);
  }
  /// Integral of the step from the window's start, in units of tau (slope 1 after the window).
  Jet ramp(Jet tau) const {
    const Jet u = window(tau);
    if (u.v <= 0.0) return Jet{};
    if (u.v >= 1.0) return (u1_ - u0_) * (Jet{ramp_end_} + u - Jet{1.0});
    return (u1_ - u0_) * horner(ramp_, u);
  }

 private:
  using Coeffs = std::array<double, 12>;
  Jet window(Jet tau) const { return (1.0 / (u1_ - u0_)) * (tau - Jet{u0_}); }
  template <class T>
  constexpr T horner(const Coeffs& c, T u) const {
    T r = c[static_cast<std::size_t>(n_ + 1)];
    for (int i = n_; i >= 0; --i) r = r * u + T{c[static_cast<std::size_t>(i)]};
    return r;
  }
  Coeffs bump_{}, step_{}, ramp_{};
  double u0_, u1_;
  int n_;
  double ramp_end_ = 0.0;
};

// Phase windows as fractions of the stride (gait_template.hpp: toe-off peak at 0.45, heel
// strike at about 0.83).
const BetaShape kLever(3, 3, 0.55, 0.85);     // rho_toe -> rho_heel, slowly: the switch costs no spike
const BetaShape kLift(3, 4, 0.46, 0.80);      // early swing (real ZUPT path: 5-6 cm at u = 0.55-0.6)
const BetaShape kPaceRamp(3, 3, 0.55, 0.70);  // the progression speeds up from mid-swing on
constexpr double kToeOff = 0.505;             // toe leaves the ground: the push-off snap

using JVec = std::array<Jet, 3>;
using JMat = std::array<std::array<Jet, 3>, 3>;

JMat mul(const JMat& a, const JMat& b) {
  JMat r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
JVec mul(const JMat& a, const JVec& x) {
  JVec r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k) r[i] += a[i][k] * x[k];
  return r;
}
JMat rot_x(Jet a) {
  const Jet c = cos(a), s = sin(a);
  return {{{1.0, 0.0, 0.0}, {0.0, c, -s}, {0.0, s, c}}};
}
JMat rot_y(Jet a) {
  const Jet c = cos(a), s = sin(a);
  return {{{c, 0.0, s}, {0.0, 1.0, 0.0}, {-s, 0.0, c}}};
}
JMat rot_z(Jet a) {
  const Jet c = cos(a), s = sin(a);
  return {{{c, -s, 0.0}, {s, c, 0.0}, {0.0, 0.0, 1.0}}};
}

FootKinematics at_rest(const Vec3& pos, double yaw, double g) {
  FootKinematics k;
  k.n_pos = pos;
  k.C_nf = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  k.f_force = k.C_nf.transpose() * Vec3(0.0, 0.0, g);
  return k;
}

FootKinematics in_stride(const FootPath& path, const Stride& s, double t) {
  const StrideShape& sh = s.shape;
  const GaitTemplate& g = kRealGaitTemplate;
  const Jet tau{(t - s.t_start) / s.duration, 1.0 / s.duration, 0.0};

  // Transients: a damped shake (impact_hz) of the stance point (and of the foot's roll and yaw) at
  // heel strike, and a smaller one when the toe leaves the ground (real walks: 3-4 g spikes).
  const double w = 2.0 * engine::kPi * sh.impact_hz;
  auto ring_at = [&](double fraction, double phase) {
    const Jet dt{t - (s.t_start + fraction * s.duration), 1.0, 0.0};
    return exp(-(1.0 / (sh.impact_sigma * sh.impact_sigma)) * (dt * dt)) * sin(w * dt + Jet{phase});
  };
  const Jet ring = ring_at(kHeelStrikePhase, 0.0);
  const Jet shake = (sh.impact / (w * w)) * ring;
  const Jet snap = (sh.toe_snap / (w * w)) * ring_at(kToeOff, 0.0);

  const Jet theta = (sh.pitch_scale * engine::kRadPerDeg) * bspline(g.pitch_deg, tau);
  const Jet phi = (sh.roll_scale * engine::kRadPerDeg) * bspline(g.roll_deg, tau) + sh.impact_roll * ring;
  // The shoe also wobbles in yaw, a quarter period behind the roll (a coning motion).
  const Jet psi = (sh.yaw_scale * engine::kRadPerDeg) * bspline(g.yaw_deg, tau) +
                  sh.impact_roll * ring_at(kHeelStrikePhase, 0.5 * engine::kPi);
  const BetaShape turn(2, 4, sh.turn_start, sh.turn_end);
  const Jet heading = Jet{s.yaw_from} + (s.yaw_to - s.yaw_from) * turn.step(tau);

  // O: stance point moving between footprints, lifted in swing, shaken at toe-off and heel strike.
  // Late swing runs faster than the template (its tail is flat at 1, so the landing only comes sooner).
  const Jet fwd = bspline(g.progression, tau + (sh.swing_pace - 1.0) * kPaceRamp.ramp(tau));
  const Jet lift = sh.lift * kLift.bump(tau);
  const Vec3 step = s.to - s.from;
  const Vec3 dir = step.norm() > 0.0 ? Vec3(step.normalized()) : Vec3::UnitX();
  JVec O{};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    O[i] = Jet{s.from[e]} + step[e] * fwd - 0.5 * dir[e] * shake;
  }
  O[2] += lift + shake + snap;

  const Jet blend = kLever.step(tau);
  JVec rho{};
  for (std::size_t i = 0; i < 3; ++i)
    rho[i] = Jet{path.lever_toe[i]} + (path.lever_heel[i] - path.lever_toe[i]) * blend;

  const JMat Rz = rot_z(heading);
  constexpr double a = kTemplateYawDeg * engine::kRadPerDeg;
  const JMat A = rot_z(Jet{a}), A_inv = rot_z(Jet{-a});
  const JMat M = mul(mul(A, mul(rot_z(psi), mul(rot_y(theta), rot_x(phi)))), A_inv);
  // Only the pitch swings the sensor about the toe or heel: the foot's yaw and roll turn it about
  // axes near the sensor (a toe pivot for them gives 1-2 g of lateral force the real walks lack).
  JVec lever = mul(mul(A, mul(rot_y(theta), A_inv)), rho);
  for (std::size_t i = 0; i < 3; ++i) lever[i] = lever[i] - rho[i];
  const JVec swing = mul(Rz, lever);
  const JMat C = mul(Rz, M);

  FootKinematics k;
  Mat3 dC;
  for (std::size_t i = 0; i < 3; ++i) {
    const Jet p = O[i] + swing[i];
    const auto r = static_cast<Eigen::Index>(i);
    k.n_pos[r] = p.v;
    k.n_vel[r] = p.d1;
    k.n_acc[r] = p.d2;
    for (std::size_t j = 0; j < 3; ++j) {
      k.C_nf(r, static_cast<Eigen::Index>(j)) = C[i][j].v;
      dC(r, static_cast<Eigen::Index>(j)) = C[i][j].d1;
    }
  }
  const Mat3 Omega = k.C_nf.transpose() * dC;  // skew(f_omega), exact up to rounding
  k.f_omega =
      Vec3(0.5 * (Omega(2, 1) - Omega(1, 2)), 0.5 * (Omega(0, 2) - Omega(2, 0)), 0.5 * (Omega(1, 0) - Omega(0, 1)));
  k.f_force = k.C_nf.transpose() * (k.n_acc + Vec3(0.0, 0.0, path.gravity));
  return k;
}

}  // namespace

FootKinematics evaluate(const FootPath& path, double t) {
  if (path.strides.empty()) return at_rest(Vec3::Zero(), 0.0, path.gravity);
  const auto it = std::upper_bound(path.strides.begin(), path.strides.end(), t,
                                   [](double x, const Stride& s) { return x < s.t_start; });
  if (it == path.strides.begin()) return at_rest(it->from, it->yaw_from, path.gravity);
  const Stride& s = *(it - 1);
  if (t >= s.t_start + s.duration) return at_rest(s.to, s.yaw_to, path.gravity);
  return in_stride(path, s, t);
}

double horizontal_path_length(const FootPath& path, double dt) {
  double length = 0.0;
  Vec3 prev = evaluate(path, 0.0).n_pos;
  const auto n = static_cast<long>(std::floor(path.duration / dt));
  for (long i = 1; i <= n; ++i) {
    const Vec3 p = evaluate(path, static_cast<double>(i) * dt).n_pos;
    length += (p - prev).head<2>().norm();
    prev = p;
  }
  return length;
}

}  // namespace pdr::datasets::sim
