#include "datasets/sim/mpu6050_model.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "datasets/sim/walk_plan.hpp"

using namespace pdr::datasets::sim;
using pdr::engine::Mat3;
using pdr::engine::Vec3;

namespace {
constexpr double kDeg = pdr::engine::kPi / 180.0;

struct Fixture {
  FootPath path;
  SensorSettings ideal = kDefaultSensor;
  ImuErrors errors;
  std::vector<double> t;
  Fixture() {
    Rng rng{3, 1};
    path = plan_walk(kDefaultGait, kSeedRegime, 22.1, rng);
    ideal.errors = false;
    Rng box_rng{3, 2}, imu_rng{3, 3};
    errors = draw_errors(ideal, draw_box(ideal, box_rng), 1, imu_rng);
    for (int k = 0; k * 0.01 < path.duration; ++k) t.push_back(k * 0.01);
  }
  pdr::engine::ImuSeries run(const ImuErrors& e) const {
    Rng noise{9};
    return sense(path, t, e, ideal, noise);
  }
  std::size_t rest() const { return static_cast<std::size_t>(path.strides.front().t_start / 0.01) - 5; }
};
}  // namespace

TEST_CASE("an ideal sensor reads the mounted foot kinematics exactly", "[sim]") {
  const Fixture f;
  const auto x = f.run(f.errors);
  for (std::size_t k = 0; k < x.size(); k += 37) {
    const FootKinematics kin = evaluate(f.path, x[k].t_s);
    CHECK((x[k].b_f - f.errors.C_fb.transpose() * kin.f_force).norm() < 1e-12);
    CHECK((x[k].b_omega - f.errors.C_fb.transpose() * kin.f_omega).norm() < 1e-12);
  }
  // At rest the accelerometer reads g (the box is pitched toe-down: negative x).
  CHECK(x[0].b_f.norm() == Approx(9.81));
  CHECK(x[0].b_f.x() < -3.0);
}

TEST_CASE("each sensor error alone shows up with its size", "[sim]") {
  const Fixture f;
  const auto ideal = f.run(f.errors);
  const std::size_t rest = f.rest();

  SECTION("gyro turn-on bias: mean rate at rest") {
    ImuErrors e = f.errors;
    e.gyro_bias = Vec3(1.5, -0.7, 0.3) * kDeg;
    const auto x = f.run(e);
    Vec3 mean = Vec3::Zero();
    for (std::size_t k = 0; k < rest; ++k) mean += x[k].b_omega / static_cast<double>(rest);
    CHECK((mean - e.gyro_bias).norm() < 1e-12);
  }
  SECTION("scale error: the signal scales") {
    ImuErrors e = f.errors;
    e.gyro_matrix(1, 1) = 1.02;
    e.accel_matrix(2, 2) = 0.97;
    const auto x = f.run(e);
    for (std::size_t k = 0; k < x.size(); k += 13) {
      CHECK(x[k].b_omega.y() == Approx(1.02 * ideal[k].b_omega.y()).margin(1e-12));
      CHECK(x[k].b_f.z() == Approx(0.97 * ideal[k].b_f.z()).margin(1e-12));
      CHECK(x[k].b_f.x() == Approx(ideal[k].b_f.x()).margin(1e-12));
    }
  }
  SECTION("accelerometer offset: mean difference") {
    ImuErrors e = f.errors;
    e.accel_offset = Vec3(0.02, -0.05, 0.1);
    const auto x = f.run(e);
    for (std::size_t k = 0; k < x.size(); k += 29) CHECK((x[k].b_f - ideal[k].b_f - e.accel_offset).norm() < 1e-12);
  }
  SECTION("white noise: sample sd as given") {
    ImuErrors e = f.errors;
    e.accel_noise = Vec3(0.03, 0.03, 0.05);
    e.gyro_noise = 0.002;
    const auto x = f.run(e);
    Vec3 sa = Vec3::Zero(), sg = Vec3::Zero();
    for (std::size_t k = 0; k < x.size(); ++k) {
      sa += (x[k].b_f - ideal[k].b_f).cwiseAbs2();
      sg += (x[k].b_omega - ideal[k].b_omega).cwiseAbs2();
    }
    const double n = static_cast<double>(x.size());
    CHECK(std::sqrt(sa.z() / n) == Approx(0.05).epsilon(0.05));
    CHECK(std::sqrt(sa.x() / n) == Approx(0.03).epsilon(0.05));
    CHECK(std::sqrt(sg.y() / n) == Approx(0.002).epsilon(0.05));
  }
  SECTION("g-sensitivity: rate offset proportional to specific force") {
    ImuErrors e = f.errors;
    e.gyro_g_sensitivity = Mat3::Identity() * (0.1 * kDeg / 9.81);
    const auto x = f.run(e);
    CHECK((x[0].b_omega - ideal[0].b_omega).norm() == Approx(0.1 * kDeg).epsilon(1e-9));
  }
  SECTION("bias drift: a random walk of the given size") {
    ImuErrors e = f.errors;
    e.gyro_drift_rw = 0.01 * kDeg;
    double var = 0.0;
    const int walks = 40;
    for (int w = 0; w < walks; ++w) {
      Rng noise{100u + static_cast<std::uint64_t>(w)};
      const auto x = sense(f.path, f.t, e, f.ideal, noise);
      const double d = x.back().b_omega.x() - ideal.back().b_omega.x();
      var += d * d / walks;
    }
    const double expected = e.gyro_drift_rw * std::sqrt(f.t.back());
    CHECK(std::sqrt(var) == Approx(expected).epsilon(0.35));
  }
}

TEST_CASE("counts: the configuration's LSB, rounded, int16 clipping last", "[sim]") {
  pdr::engine::ImuSample s;
  s.b_f = Vec3(9.81, -3.0 * 9.81, 0.5 * 9.81 / 16384.0 * 1.2);
  s.b_omega = Vec3(100.0 * kDeg, -300.0 * kDeg, 0.0);
  const auto c00 = to_counts(s, {0, 0});
  CHECK(c00[0] == 16384);
  CHECK(c00[1] == -32768);  // -3 g clips at +-2 g
  CHECK(c00[2] == 1);       // 0.6 LSB rounds to 1
  CHECK(c00[3] == 13100);
  CHECK(c00[4] == -32768);  // -300 deg/s clips at +-250
  const auto c33 = to_counts(s, {3, 3});
  CHECK(c33[1] == -6144);
  CHECK(c33[4] == -4920);
}

TEST_CASE("timestamps: 10 ms steps, a few late, never early", "[sim]") {
  SensorSettings s = kDefaultSensor;
  s.late_step_probability = 0.01;
  Rng rng{5};
  const auto t = draw_timestamps(s, 300.0, rng);
  std::size_t late = 0, long_late = 0;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const auto d = t[k] - t[k - 1];
    REQUIRE(d >= 10);
    REQUIRE(d <= 24);
    if (d != 10) {
      ++late;
      long_late += d > 16;
      CHECK(d >= 11);
    }
  }
  CHECK(static_cast<double>(late) / static_cast<double>(t.size()) == Approx(0.01).epsilon(0.3));
  // Most late steps are 11-16 ms, one in ten longer (real: 53 of 59).
  CHECK(static_cast<double>(long_late) / static_cast<double>(late) == Approx(0.1).epsilon(0.5));
}

TEST_CASE("heel-strike ring: no net velocity or angle, but a 100 Hz poll aliases it", "[sim]") {
  StrikeShock k;  // 100 Hz, sigma 8 ms, at t = 0
  k.phase = 0.5 * pdr::engine::kPi;
  k.f_amp = Vec3(10.0, 0.0, 0.0);  // m/s^2
  k.w_amp = Vec3(0.0, 5.0, 0.0);   // rad/s
  const std::vector<StrikeShock> shocks{k};
  // Continuous time (trapezoid at 10 us over +-5 sigma): the box returns to rest on the foot.
  double dv = 0.0, dangle = 0.0, peak = 0.0;
  const double h = 1e-5;
  for (int i = -4000; i <= 4000; ++i) {
    const double w = (i == -4000 || i == 4000) ? 0.5 : 1.0;
    dv += w * h * shock_force(shocks, i * h).x();
    dangle += w * h * shock_rate(shocks, i * h).y();
    peak = std::max(peak, std::abs(shock_force(shocks, i * h).x()));
  }
  CHECK(std::abs(dv) < 1e-6);                // m/s, against 0.14 m/s below
  CHECK(std::abs(dangle) < 1e-7);            // rad
  CHECK(peak == Approx(10.0).epsilon(0.1));  // the amplitude is the acceleration's
  // Point samples 10 ms apart on the ring's own period see -A g(t) sin(phase) at every sample:
  // the rectangle sum is -A sigma sqrt(pi) (Poisson summation: the aliases are e^-(0.8 pi)^2
  // = 0.2 % smaller), the net velocity a strapdown integration keeps until the next ZUPT.
  double dv_polled = 0.0;
  for (int i = -5; i <= 5; ++i) dv_polled += 0.01 * shock_force(shocks, 0.01 * i).x();
  CHECK(dv_polled == Approx(-10.0 * 0.008 * std::sqrt(pdr::engine::kPi)).epsilon(0.1));
  CHECK(shock_force(shocks, 0.05).norm() == 0.0);  // beyond 5 sigma
}

TEST_CASE("heel-strike ring: one per stride at heel strike, none for an ideal sensor", "[sim]") {
  const Fixture f;
  Rng rng{5};
  const auto shocks = draw_shocks(f.path, kDefaultSensor, rng);
  REQUIRE(shocks.size() == f.path.strides.size());
  for (std::size_t i = 0; i < shocks.size(); ++i) {
    const Stride& s = f.path.strides[i];
    CHECK(shocks[i].t_s == Approx(s.t_start + kHeelStrikePhase * s.duration));
    CHECK(shocks[i].hz >= kDefaultSensor.shock_hz_min);
    CHECK(shocks[i].hz <= kDefaultSensor.shock_hz_max);
  }
  Rng rng2{5};
  CHECK(draw_shocks(f.path, f.ideal, rng2).empty());
  // The ring changes the readings only around heel strikes, and not the true path.
  const auto plain = sample_motion(f.path, f.t, kDefaultSensor);
  const auto rung = sample_motion(f.path, f.t, kDefaultSensor, shocks);
  std::size_t changed = 0;
  for (std::size_t k = 0; k < f.t.size(); ++k) {
    CHECK(rung.n_pos[k] == plain.n_pos[k]);
    changed += rung.f_force[k] != plain.f_force[k];
  }
  CHECK(changed > 0);
  CHECK(changed <= 9 * shocks.size());  // +-5 sigma = 80 ms: at most 9 samples 10 ms apart
}
