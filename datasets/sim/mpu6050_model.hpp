#pragma once
// MPU-6050 model (simulator.md "MPU-6050 facts"): mounting, scale and cross-axis errors,
// offsets, turn-on gyro bias, slow bias drift, g-sensitivity, DLPF, white noise, jittered
// 100 Hz point sampling, quantisation with the configuration's LSB and int16 clipping last.
// Datasheet tolerances are read as 3 sigma. Where the real walks (shared/datasets/iez) pin a
// device's behaviour down better than the datasheet does, the default says so.
#include <array>
#include <cstdint>
#include <vector>

#include "datasets/sim/foot_motion.hpp"
#include "datasets/sim/gait_template.hpp"
#include "datasets/sim/prng.hpp"
#include "engine/mpu6050.hpp"

namespace pdr::datasets::sim {

using Triple = std::array<double, 3>;

/// One device's own errors, as the real box's two IMUs show them.
struct DeviceSettings {
  Triple tilt_deg{};                ///< roll, pitch, yaw of the IMU in the box [deg]
  Triple accel_offset_mg{};         ///< mean zero-g offset of this device [mg]
  Triple gyro_bias_dps{};           ///< mean turn-on bias of this device [deg/s]
};

struct SensorSettings {
  // Box on the foot (simulator.md: pitched about 30 deg toe-down in stance, yawed about 15 deg).
  Triple box_rpy_deg{6.3, 27.4, kTemplateYawDeg};  ///< mean roll, pitch, yaw of the box on the foot [deg]
  Triple box_rpy_sd_deg{1.0, 1.5, 2.5};  ///< walk-to-walk spread (re-strapping) [deg]
  // The two IMUs' tilts differ by about 8 deg; rest readings of the real files set the rest.
  std::array<DeviceSettings, 2> device{
      DeviceSettings{{0.0, -4.3, 0.0}, {18.0, 0.0, -22.0}, {1.0, 0.45, 0.2}},
      DeviceSettings{{0.0, 4.3, 0.0}, {0.0, 0.0, 3.0}, {-0.7, 0.15, -0.75}}};
  std::array<double, 2> accel_offset_sd_mg{7.0, 2.0};  ///< turn-on offset spread per walk [mg]
  double gyro_bias_sd_dps = 0.25;   ///< turn-on bias spread per walk [deg/s]
  double accel_scale_sd = 0.01;     ///< datasheet +-3 % [1]
  // The prototype's gyros are much better than the datasheet's +-3 % scale and +-2 % cross-axis
  // (as 3 sigma: 0.01 and 0.0067): with those, 9IEZ on simulated C33 walks gives EP median 0.011
  // and p90 0.034, against 0.005 and 0.012 on the real walks; these values give 0.004 and 0.011.
  double gyro_scale_sd = 0.002;     ///< [1]
  double cross_axis_sd = 0.0015;    ///< [1], accelerometer and gyroscope
  double gyro_g_sensitivity_sd_dps_per_g = 0.1;   ///< datasheet typ. 0.1 deg/s/g [deg/s/g]
  double gyro_drift_rw_dps_per_sqrt_s = 0.004;    ///< slow bias random walk [deg/s/sqrt(s)]
  Triple accel_noise_mg{3.4, 3.45, 5.0};  ///< white noise per sample at DLPF_CFG 0 (real walks) [mg]
  double gyro_noise_dps = 0.105;         ///< per sample at DLPF_CFG 0 (real walks) [deg/s]
  int dlpf_cfg = 0;                      ///< register 26 DLPF_CFG, 0..6
  double sample_period_ms = 10.0;        ///< ESP-32 timer period [ms]
  double late_step_probability = 0.0015; ///< steps that come late (real: 0.15 %)
  int late_step_min_ms = 11;             ///< a late step is usually 11-16 ms, sometimes up to 24 [ms]
  int late_step_typical_max_ms = 16;     ///< (real: 53 of 59 late steps within 11-16 ms)
  int late_step_max_ms = 24;
  double late_step_long_fraction = 0.1;  ///< share of late steps above the typical range [1]
  std::int64_t first_timestamp_min_ms = 20000;  ///< board uptime at the first sample [ms]
  std::int64_t first_timestamp_max_ms = 60000;
  bool errors = true;      ///< false: ideal sensor (no mounting errors beyond the box, no noise)
};
inline constexpr SensorSettings kDefaultSensor{};

/// Errors drawn for one IMU on one walk (SI; matrices act on foot-frame-free body readings).
struct ImuErrors {
  engine::Mat3 C_fb = engine::Mat3::Identity();  ///< body-to-foot rotation (box and device tilt)
  engine::Mat3 accel_matrix = engine::Mat3::Identity();  ///< I + scale + cross-axis
  engine::Mat3 gyro_matrix = engine::Mat3::Identity();
  engine::Vec3 accel_offset = engine::Vec3::Zero();  ///< [m/s^2]
  engine::Vec3 gyro_bias = engine::Vec3::Zero();     ///< turn-on bias [rad/s]
  engine::Mat3 gyro_g_sensitivity = engine::Mat3::Zero();  ///< [rad/s per m/s^2]
  double gyro_drift_rw = 0.0;        ///< [rad/s/sqrt(s)]
  engine::Vec3 accel_noise = engine::Vec3::Zero();  ///< per-sample sd [m/s^2]
  double gyro_noise = 0.0;           ///< per-sample sd [rad/s]
};

/// Box orientation on the foot shared by both IMUs of a walk, then each device's errors.
engine::Mat3 draw_box(const SensorSettings& s, Rng& rng);
ImuErrors draw_errors(const SensorSettings& s, const engine::Mat3& C_f_box, int imu, Rng& rng);

/// Timestamps of the polled samples: 10 ms steps, a few late ones, no catch-up [ms].
std::vector<std::int64_t> draw_timestamps(const SensorSettings& s, double duration_s, Rng& rng);

/// The foot's specific force and rate as the sensor's DLPF delivers them at the sample times
/// (foot frame), and the true position there; shared by the two IMUs of a box.
struct MotionSamples {
  std::vector<engine::Vec3> f_force, f_omega, n_pos;
};
/// With s.errors false there is no gyro group delay at DLPF_CFG 0 (ideal sensor).
MotionSamples sample_motion(const FootPath& path, const std::vector<double>& t_s, const SensorSettings& s);

/// Readings of one IMU at the given times (seconds from the start of the motion), in SI,
/// before quantisation. `rng` drives the noise and the bias drift.
engine::ImuSeries sense(const MotionSamples& m, const std::vector<double>& t_s, const ImuErrors& e,
                        const SensorSettings& s, Rng& rng);
inline engine::ImuSeries sense(const FootPath& path, const std::vector<double>& t_s, const ImuErrors& e,
                               const SensorSettings& s, Rng& rng) {
  return sense(sample_motion(path, t_s, s), t_s, e, s, rng);
}

/// SI reading to raw counts with the configuration's LSB (algorithms.md s.1), clipped last.
std::array<std::int32_t, 6> to_counts(const engine::ImuSample& x, engine::RangeConfig config);

}  // namespace pdr::datasets::sim
