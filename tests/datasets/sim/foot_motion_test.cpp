#include "datasets/sim/foot_motion.hpp"

#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "datasets/sim/walk_plan.hpp"

using namespace pdr::datasets::sim;
using pdr::engine::Mat3;
using pdr::engine::Vec3;

namespace {
FootPath seeded_path(std::uint64_t seed, double length = 22.1) {
  Rng rng{seed, 7};
  return plan_walk(kDefaultGait, kSeedRegime, length, rng);
}
}  // namespace

TEST_CASE("ideal signals integrated at 1 kHz reproduce the true trajectory within 1 cm", "[sim]") {
  // RK4 on (q, v, p) with the ideal body rate and specific force: dq/dt = q (x) [0, w] / 2,
  // dv/dt = C(q) f - g, dp/dt = v. Only the signals enter, never the pose.
  using Quat = Eigen::Quaterniond;
  struct State { Quat q; Vec3 v, p; };
  struct Deriv { Eigen::Vector4d dq; Vec3 dv, dp; };
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const FootPath path = seeded_path(seed);
    const Vec3 g(0.0, 0.0, path.gravity);
    auto deriv = [&](const State& x, double t) {
      const FootKinematics k = evaluate(path, t);
      const Quat w(0.0, k.f_omega.x(), k.f_omega.y(), k.f_omega.z());
      const Quat qd = x.q * w;
      return Deriv{0.5 * qd.coeffs(), x.q.normalized().toRotationMatrix() * k.f_force - g, x.v};
    };
    auto add = [](const State& x, const Deriv& d, double h) {
      State y;
      y.q.coeffs() = x.q.coeffs() + h * d.dq;
      y.v = x.v + h * d.dv;
      y.p = x.p + h * d.dp;
      return y;
    };
    const FootKinematics k0 = evaluate(path, 0.0);
    State x{Quat(k0.C_nf), k0.n_vel, k0.n_pos};
    const double dt = 1e-3;
    double worst = 0.0, worst_angle = 0.0;
    const auto n = static_cast<long>(path.duration / dt);
    for (long k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * dt;
      const Deriv d1 = deriv(x, t), d2 = deriv(add(x, d1, dt / 2), t + dt / 2), d3 = deriv(add(x, d2, dt / 2), t + dt / 2),
                  d4 = deriv(add(x, d3, dt), t + dt);
      x.q.coeffs() += dt / 6 * (d1.dq + 2 * d2.dq + 2 * d3.dq + d4.dq);
      x.q.normalize();
      x.v += dt / 6 * (d1.dv + 2 * d2.dv + 2 * d3.dv + d4.dv);
      x.p += dt / 6 * (d1.dp + 2 * d2.dp + 2 * d3.dp + d4.dp);
      const FootKinematics truth = evaluate(path, t + dt);
      worst = std::max(worst, (x.p - truth.n_pos).norm());
      worst_angle = std::max(worst_angle, Eigen::AngleAxisd(x.q.toRotationMatrix().transpose() * truth.C_nf).angle());
    }
    INFO("seed " << seed);
    CHECK(worst < 0.01);
    CHECK(worst_angle < 1e-5);
  }
}

TEST_CASE("the walk is a closed clockwise rectangle, starting and ending at rest", "[sim]") {
  const FootPath path = seeded_path(11);
  const FootKinematics a = evaluate(path, 0.0), b = evaluate(path, path.duration);
  CHECK((a.n_pos - b.n_pos).norm() < 1e-12);
  CHECK(a.n_vel.norm() == 0.0);
  CHECK(b.n_vel.norm() == 0.0);
  CHECK(a.f_force.z() == Approx(path.gravity));
  // Footprints: perimeter is the true length; three right turns of 90 deg (headings are the
  // foot's, jittered by a few degrees).
  double perimeter = 0.0;
  for (const auto& s : path.strides) perimeter += (s.to - s.from).norm();
  CHECK(perimeter == Approx(22.1).epsilon(1e-9));
  const double turned = path.strides.back().yaw_to - path.strides.front().yaw_from;
  CHECK(turned * 180.0 / pdr::engine::kPi == Approx(-270.0).margin(12.0));
  CHECK(path.strides.size() >= 18);
  CHECK(path.strides.size() <= 21);
}

TEST_CASE("velocity, acceleration and rate are the derivatives of the pose", "[sim]") {
  const FootPath path = seeded_path(5);
  const auto& s = path.strides[5];
  const double h = 1e-6;
  for (double f : {0.1, 0.3, 0.5, 0.79, 0.9}) {
    const double t = s.t_start + f * s.duration;
    const FootKinematics k0 = evaluate(path, t - h), k = evaluate(path, t), k1 = evaluate(path, t + h);
    CHECK(((k1.n_pos - k0.n_pos) / (2 * h) - k.n_vel).norm() < 1e-5 * (1.0 + k.n_vel.norm()));
    CHECK(((k1.n_vel - k0.n_vel) / (2 * h) - k.n_acc).norm() < 1e-4 * (1.0 + k.n_acc.norm()));
    const Mat3 dC = (k1.C_nf - k0.C_nf) / (2 * h);
    CHECK((k.C_nf.transpose() * dC - pdr::engine::skew(k.f_omega)).norm() < 1e-5 * (1.0 + k.f_omega.norm()));
  }
}
