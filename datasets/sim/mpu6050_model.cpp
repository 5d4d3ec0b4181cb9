#include "datasets/sim/mpu6050_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace pdr::datasets::sim {

namespace {
using engine::Mat3;
using engine::Vec3;
constexpr double kMg = 9.81e-3;  // m/s^2 per mg, with the g of the counts->SI conversion

Mat3 rpy(const Triple& deg) {
  return (Eigen::AngleAxisd(deg[2] * engine::kRadPerDeg, Vec3::UnitZ()) *
          Eigen::AngleAxisd(deg[1] * engine::kRadPerDeg, Vec3::UnitY()) *
          Eigen::AngleAxisd(deg[0] * engine::kRadPerDeg, Vec3::UnitX()))
      .toRotationMatrix();
}

/// I + diag(scale) + off-diagonal cross-axis terms.
Mat3 scale_cross(double scale_sd, double cross_sd, Rng& rng) {
  Mat3 m = Mat3::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) += rng.normal(0.0, i == j ? scale_sd : cross_sd);
  return m;
}

// Register map rev 4.2, register 26: accelerometer / gyroscope bandwidth [Hz] and delay [ms].
constexpr std::array<double, 7> kAccelBandwidth{260, 184, 94, 44, 21, 10, 5};
constexpr std::array<double, 7> kGyroBandwidth{256, 188, 98, 42, 20, 10, 5};
constexpr std::array<double, 7> kGyroDelayMs{0.98, 1.9, 2.8, 4.8, 8.3, 13.4, 18.6};

/// Two equal first-order poles with -3 dB at `bandwidth`, stepped at 1 kHz (DLPF_CFG 1..6).
struct TwoPole {
  double alpha;
  Vec3 y1 = Vec3::Zero(), y2 = Vec3::Zero();
  bool started = false;
  explicit TwoPole(double bandwidth) {
    const double pole_hz = bandwidth / std::sqrt(std::sqrt(2.0) - 1.0);
    alpha = 1.0 - std::exp(-2.0 * engine::kPi * pole_hz * 1e-3);
  }
  Vec3 operator()(const Vec3& x) {
    if (!started) y1 = y2 = x, started = true;
    y1 += alpha * (x - y1);
    y2 += alpha * (y1 - y2);
    return y2;
  }
};
}  // namespace

Mat3 draw_box(const SensorSettings& s, Rng& rng) {
  Triple a{};
  for (std::size_t i = 0; i < 3; ++i) a[i] = rng.normal(s.box_rpy_deg[i], s.box_rpy_sd_deg[i]);
  return rpy(a);
}

ImuErrors draw_errors(const SensorSettings& s, const Mat3& C_f_box, int imu, Rng& rng) {
  if (imu != 1 && imu != 2) throw std::invalid_argument("IMU must be 1 or 2");
  const auto idx = static_cast<std::size_t>(imu - 1);
  const DeviceSettings& d = s.device[idx];
  ImuErrors e;
  e.C_fb = C_f_box * rpy(d.tilt_deg);
  // Draw everything even for an ideal sensor, so switching errors off changes nothing else.
  const Mat3 am = scale_cross(s.accel_scale_sd, s.cross_axis_sd, rng);
  const Mat3 gm = scale_cross(s.gyro_scale_sd, s.cross_axis_sd, rng);
  Vec3 off, bias, gsens;
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    off[i] = rng.normal(d.accel_offset_mg[k], s.accel_offset_sd_mg[idx]) * kMg;
    bias[i] = rng.normal(d.gyro_bias_dps[k], s.gyro_bias_sd_dps) * engine::kRadPerDeg;
    gsens[i] = rng.normal(0.0, s.gyro_g_sensitivity_sd_dps_per_g) * engine::kRadPerDeg / 9.81;
  }
  if (!s.errors) return e;
  e.accel_matrix = am;
  e.gyro_matrix = gm;
  e.accel_offset = off;
  e.gyro_bias = bias;
  e.gyro_g_sensitivity = gsens.asDiagonal();
  e.gyro_drift_rw = s.gyro_drift_rw_dps_per_sqrt_s * engine::kRadPerDeg;
  const auto cfg = static_cast<std::size_t>(std::clamp(s.dlpf_cfg, 0, 6));
  const double accel_bw = std::sqrt(kAccelBandwidth[cfg] / kAccelBandwidth[0]);
  const double gyro_bw = std::sqrt(kGyroBandwidth[cfg] / kGyroBandwidth[0]);
  for (int i = 0; i < 3; ++i) e.accel_noise[i] = s.accel_noise_mg[static_cast<std::size_t>(i)] * kMg * accel_bw;
  e.gyro_noise = s.gyro_noise_dps * engine::kRadPerDeg * gyro_bw;
  return e;
}

std::vector<std::int64_t> draw_timestamps(const SensorSettings& s, double duration_s, Rng& rng) {
  std::vector<std::int64_t> t;
  const auto span = static_cast<double>(s.first_timestamp_max_ms - s.first_timestamp_min_ms);
  const std::int64_t t0 = s.first_timestamp_min_ms + static_cast<std::int64_t>(std::floor(rng.uniform() * span));
  const auto step = static_cast<std::int64_t>(std::lround(s.sample_period_ms));
  auto late_step = [&] {  // integer ms, uniform within the typical or the long range
    const bool longer = rng.uniform() < s.late_step_long_fraction;
    const int lo = longer ? s.late_step_typical_max_ms + 1 : s.late_step_min_ms;
    const int hi = longer ? s.late_step_max_ms : s.late_step_typical_max_ms;
    return lo + static_cast<std::int64_t>(std::floor(rng.uniform() * (hi - lo + 1)));
  };
  for (std::int64_t x = t0; static_cast<double>(x - t0) * 1e-3 <= duration_s;) {
    t.push_back(x);
    x += rng.uniform() < s.late_step_probability ? late_step() : step;
  }
  return t;
}

std::vector<StrikeShock> draw_shocks(const FootPath& path, const SensorSettings& s, Rng& rng) {
  std::vector<StrikeShock> out;
  if (!s.errors) return out;
  for (const Stride& st : path.strides) {
    StrikeShock k;
    k.t_s = st.t_start + kHeelStrikePhase * st.duration;
    k.hz = s.shock_hz_min + (s.shock_hz_max - s.shock_hz_min) * rng.uniform();
    k.phase = 2.0 * engine::kPi * rng.uniform();
    k.sigma_s = s.shock_width_ms * 1e-3;
    for (int i = 0; i < 3; ++i) {
      const auto j = static_cast<std::size_t>(i);
      k.f_amp[i] = rng.normal(0.0, s.shock_accel_sd_g[j]) * engine::kReferenceGravity;
      k.w_amp[i] = rng.normal(0.0, s.shock_gyro_sd_dps[j]) * engine::kRadPerDeg;
    }
    if (k.f_amp.norm() > 0.0 || k.w_amp.norm() > 0.0) out.push_back(k);
  }
  return out;
}

namespace {
/// Sum over the shocks within 5 sigma of t of amp * (d/dt)^order [g(t) sin(w (t - t_s) + phase)] / w^order.
template <int Order>
Vec3 shock_sum(const std::vector<StrikeShock>& shocks, double t, Vec3 StrikeShock::*amp) {
  Vec3 sum = Vec3::Zero();
  for (const auto& k : shocks) {
    const double u = t - k.t_s;
    if (std::abs(u) > 5.0 * k.sigma_s) continue;
    const double w = 2.0 * engine::kPi * k.hz, s2 = k.sigma_s * k.sigma_s;
    const double g = std::exp(-u * u / s2), g1 = -2.0 * u / s2 * g, g2 = (4.0 * u * u / (s2 * s2) - 2.0 / s2) * g;
    const double sn = std::sin(w * u + k.phase), cs = std::cos(w * u + k.phase);
    const double d = Order == 1 ? (g1 * sn + w * g * cs) / w : (g2 * sn + 2.0 * w * g1 * cs - w * w * g * sn) / (w * w);
    sum += d * (k.*amp);
  }
  return sum;
}
}  // namespace

Vec3 shock_force(const std::vector<StrikeShock>& shocks, double t) {
  return shock_sum<2>(shocks, t, &StrikeShock::f_amp);
}
Vec3 shock_rate(const std::vector<StrikeShock>& shocks, double t) {
  return shock_sum<1>(shocks, t, &StrikeShock::w_amp);
}

MotionSamples sample_motion(const FootPath& path, const std::vector<double>& t_s, const SensorSettings& s,
                            const std::vector<StrikeShock>& shocks) {
  if (s.dlpf_cfg < 0 || s.dlpf_cfg > 6) throw std::invalid_argument("DLPF_CFG must be 0..6");
  const auto cfg = static_cast<std::size_t>(s.dlpf_cfg);
  MotionSamples m;
  m.f_force.resize(t_s.size());
  m.f_omega.resize(t_s.size());
  m.n_pos.resize(t_s.size());
  // DLPF_CFG 0 (the prototype's): 260/256 Hz is flat over the foot's band; the gyro's 0.98 ms
  // delay remains, so the readings are point samples of the motion (gyro 0.98 ms earlier).
  // Higher settings: the filter on a 1 kHz grid of the motion.
  if (cfg == 0) {
    const double gyro_delay = s.errors ? kGyroDelayMs[0] * 1e-3 : 0.0;
    for (std::size_t k = 0; k < t_s.size(); ++k) {
      const FootKinematics a = evaluate(path, t_s[k]);
      m.f_force[k] = a.f_force + shock_force(shocks, t_s[k]);
      m.n_pos[k] = a.n_pos;
      const double t_gyro = t_s[k] - gyro_delay;
      m.f_omega[k] = (gyro_delay > 0.0 ? evaluate(path, t_gyro).f_omega : a.f_omega) + shock_rate(shocks, t_gyro);
    }
    return m;
  }
  TwoPole fa(kAccelBandwidth[cfg]), fg(kGyroBandwidth[cfg]);
  Vec3 fy = Vec3::Zero(), wy = Vec3::Zero(), py = Vec3::Zero();
  long ms = -1;
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    const long target = std::lround(t_s[k] * 1e3);
    for (; ms < target; ++ms) {
      const double t = static_cast<double>(ms + 1) * 1e-3;
      const FootKinematics a = evaluate(path, t);
      fy = fa(a.f_force + shock_force(shocks, t));
      wy = fg(a.f_omega + shock_rate(shocks, t));
      py = a.n_pos;
    }
    m.f_force[k] = fy;
    m.f_omega[k] = wy;
    m.n_pos[k] = py;
  }
  return m;
}

engine::ImuSeries sense(const MotionSamples& m, const std::vector<double>& t_s, const ImuErrors& e,
                        const SensorSettings& /*s: the errors are already in e*/, Rng& rng) {
  if (m.f_force.size() != t_s.size()) throw std::invalid_argument("motion samples and times differ in length");
  const Mat3 C_bf = e.C_fb.transpose();
  engine::ImuSeries out(t_s.size());
  Vec3 drift = Vec3::Zero();
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    if (k > 0) {
      const double sd = e.gyro_drift_rw * std::sqrt(std::max(0.0, t_s[k] - t_s[k - 1]));
      for (int i = 0; i < 3; ++i) drift[i] += sd * rng.normal();
    }
    Vec3 na, ng;
    for (int i = 0; i < 3; ++i) {
      na[i] = e.accel_noise[i] * rng.normal();
      ng[i] = e.gyro_noise * rng.normal();
    }
    const Vec3 f = C_bf * m.f_force[k], w = C_bf * m.f_omega[k];
    out[k].t_s = t_s[k];
    out[k].b_f = e.accel_matrix * f + e.accel_offset + na;
    out[k].b_omega = e.gyro_matrix * w + e.gyro_bias + drift + e.gyro_g_sensitivity * f + ng;
  }
  return out;
}

std::array<std::int32_t, 6> to_counts(const engine::ImuSample& x, engine::RangeConfig config) {
  const double a_scale = engine::kAccelLsbPerG[static_cast<std::size_t>(config.accel)] / engine::kReferenceGravity;
  const double g_scale = engine::kGyroLsbPerDps[static_cast<std::size_t>(config.gyro)] * 180.0 / engine::kPi;
  auto count = [](double v) {  // round half away from zero, then clip (last)
    const double r =
        std::clamp(std::round(v), static_cast<double>(engine::kCountMin), static_cast<double>(engine::kCountMax));
    return static_cast<std::int32_t>(r);
  };
  std::array<std::int32_t, 6> c{};
  for (int i = 0; i < 3; ++i) {
    c[static_cast<std::size_t>(i)] = count(x.b_f[i] * a_scale);
    c[static_cast<std::size_t>(i + 3)] = count(x.b_omega[i] * g_scale);
  }
  return c;
}

}  // namespace pdr::datasets::sim
