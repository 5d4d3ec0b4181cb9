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
  struct State {
    Quat q;
    Vec3 v, p;
  };
  struct Deriv {
    Eigen::Vector4d dq;
    Vec3 dv, dp;
  };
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
      const Deriv d1 = deriv(x, t), d2 = deriv(add(x, d1, dt / 2), t + dt / 2),
                  d3 = deriv(add(x, d2, dt / 2), t + dt / 2), d4 = deriv(add(x, d3, dt), t + dt);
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
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    INFO("seed " << seed);
    const FootPath path = seeded_path(seed);
    const FootKinematics a = evaluate(path, 0.0), b = evaluate(path, path.duration);
    CHECK((a.n_pos - b.n_pos).norm() < 1e-12);
    CHECK(a.n_vel.norm() == 0.0);
    CHECK(b.n_vel.norm() == 0.0);
    CHECK(a.f_force.z() == Approx(path.gravity));
    // Footprints lie on the course rectangle (perimeter 22.1 m); each of the three corners is cut
    // by one diagonal stride whose ends are 0.4-0.7 m from it, so the footprint chords sum to the
    // course length less what the cuts save.
    const double W = kDefaultGait.width, L = 22.1 / 2.0 - W;
    auto side_of = [&](const Vec3& p) {  // 0..3 clockwise from the start, -1 off the rectangle
      if (std::abs(p.y()) < 1e-9 && p.x() > -1e-9 && p.x() < L - 1e-9) return 0;
      if (std::abs(p.x() - L) < 1e-9 && p.y() < 1e-9 && p.y() > -W + 1e-9) return 1;
      if (std::abs(p.y() + W) < 1e-9 && p.x() < L + 1e-9 && p.x() > 1e-9) return 2;
      if (std::abs(p.x()) < 1e-9 && p.y() > -W - 1e-9 && p.y() < 1e-9) return 3;
      return -1;
    };
    const Vec3 corners[3] = {Vec3(L, 0, 0), Vec3(L, -W, 0), Vec3(0, -W, 0)};
    double chords = 0.0, saved = 0.0;
    int cuts = 0;
    for (const auto& s : path.strides) {
      const int from_side = side_of(s.from), to_side = side_of(s.to);
      REQUIRE(from_side >= 0);
      REQUIRE(to_side >= 0);
      chords += (s.to - s.from).norm();
      if (to_side == from_side || (from_side == 3 && s.to.norm() < 1e-12)) continue;  // the walk ends at its start
      REQUIRE(to_side == from_side + 1);
      const Vec3& c = corners[from_side];
      const double before = (c - s.from).norm(), after = (s.to - c).norm();
      CHECK(before >= kDefaultGait.corner_cut_min - 1e-9);
      CHECK(before <= kDefaultGait.corner_cut_max + 1e-9);
      CHECK(after >= kDefaultGait.corner_cut_min - 1e-9);
      CHECK(after <= kDefaultGait.corner_cut_max + 1e-9);
      saved += before + after - (s.to - s.from).norm();
      ++cuts;
    }
    CHECK(cuts == 3);
    CHECK(chords + saved == Approx(22.1).epsilon(1e-9));
    const double turned = path.strides.back().yaw_to - path.strides.front().yaw_from;
    CHECK(turned * 180.0 / pdr::engine::kPi == Approx(-270.0).margin(14.0));
    CHECK(path.strides.size() >= 18);
    CHECK(path.strides.size() <= 21);  // real walks 18-20
  }
}

TEST_CASE("velocity, acceleration and rate are the derivatives of the pose", "[sim]") {
  const FootPath path = seeded_path(5);
  const auto& s = path.strides[5];
  const double h = 1e-6;
  for (double f : {0.1, 0.3, 0.5, 0.6, 0.7, 0.79, 0.9}) {  // 0.55-0.7: the late-swing pace ramp
    const double t = s.t_start + f * s.duration;
    const FootKinematics k0 = evaluate(path, t - h), k = evaluate(path, t), k1 = evaluate(path, t + h);
    CHECK(((k1.n_pos - k0.n_pos) / (2 * h) - k.n_vel).norm() < 1e-5 * (1.0 + k.n_vel.norm()));
    CHECK(((k1.n_vel - k0.n_vel) / (2 * h) - k.n_acc).norm() < 1e-4 * (1.0 + k.n_acc.norm()));
    const Mat3 dC = (k1.C_nf - k0.C_nf) / (2 * h);
    CHECK((k.C_nf.transpose() * dC - pdr::engine::skew(k.f_omega)).norm() < 1e-5 * (1.0 + k.f_omega.norm()));
  }
}
