#pragma once
// MPU-6050 model (docs/methods/simulator.md s2): mounting, scale and cross-axis errors,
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
#include "engine/ins/mpu6050.hpp"

namespace pdr::datasets::sim {

using Triple = std::array<double, 3>;

/// One device's own errors, as the real box's two IMUs show them.
struct DeviceSettings {
  Triple tilt_deg{};         ///< roll, pitch, yaw of the IMU in the box [deg]
  Triple accel_offset_mg{};  ///< mean zero-g offset of this device [mg]
  Triple gyro_bias_dps{};    ///< mean turn-on bias of this device [deg/s]
};

struct SensorSettings {
  // Box on the foot (docs/methods/simulator.md s1: pitched about 30 deg toe-down in stance, yawed about 15 deg).
  Triple box_rpy_deg{6.3, 27.4, kTemplateYawDeg};  ///< mean roll, pitch, yaw of the box on the foot [deg]
  Triple box_rpy_sd_deg{1.0, 1.5, 2.5};            ///< walk-to-walk spread (re-strapping) [deg]
  // The two IMUs' tilts differ by about 8 deg; rest readings of the real files set the rest.
  std::array<DeviceSettings, 2> device{DeviceSettings{{0.0, -4.3, 0.0}, {18.0, 0.0, -22.0}, {1.0, 0.45, 0.2}},
                                       DeviceSettings{{0.0, 4.3, 0.0}, {0.0, 0.0, 3.0}, {-0.7, 0.15, -0.75}}};
  std::array<double, 2> accel_offset_sd_mg{7.0, 2.0};  ///< turn-on offset spread per walk [mg]
  double gyro_bias_sd_dps = 0.25;                      ///< turn-on bias spread per walk [deg/s]
  double accel_scale_sd = 0.01;                        ///< datasheet +-3 % [1]
  // The prototype's gyros are much better than the datasheet's +-3 % scale and +-2 % cross-axis
  // (as 3 sigma: 0.01 and 0.0067): with those, 9IEZ on simulated C33 walks gives EP median 0.011
  // and p90 0.034, against 0.005 and 0.012 on the real walks; these values give 0.004 and 0.011.
  double gyro_scale_sd = 0.002;                  ///< [1]
  double cross_axis_sd = 0.0015;                 ///< [1], accelerometer and gyroscope
  double gyro_g_sensitivity_sd_dps_per_g = 0.1;  ///< datasheet typ. 0.1 deg/s/g [deg/s/g]
  double gyro_drift_rw_dps_per_sqrt_s = 0.004;   ///< slow bias random walk [deg/s/sqrt(s)]
  Triple accel_noise_mg{3.4, 3.45, 5.0};         ///< white noise per sample at DLPF_CFG 0 (real walks) [mg]
  double gyro_noise_dps = 0.105;                 ///< per sample at DLPF_CFG 0 (real walks) [deg/s]
  int dlpf_cfg = 0;                              ///< register 26 DLPF_CFG, 0..6
  double sample_period_ms = 10.0;                ///< ESP-32 timer period [ms]
  double late_step_probability = 0.0015;         ///< steps that come late (real: 0.15 %)
  int late_step_min_ms = 11;                     ///< a late step is usually 11-16 ms, sometimes up to 24 [ms]
  int late_step_typical_max_ms = 16;             ///< (real: 53 of 59 late steps within 11-16 ms)
  int late_step_max_ms = 24;
  double late_step_long_fraction = 0.1;         ///< share of late steps above the typical range [1]
  std::int64_t first_timestamp_min_ms = 20000;  ///< board uptime at the first sample [ms]
  std::int64_t first_timestamp_max_ms = 60000;
  // The box rings on its strap after each heel strike: a Gaussian-windowed oscillation of the
  // box against the foot (StrikeShock), zero-mean in velocity and angle, at 40-100 Hz, the band
  // where shoe IMUs sampled at 200 Hz show the heel-strike transient (gaitmap's example walk:
  // 9 g vertical and 2-3.5 g horizontal peaks above 30 Hz, 240-290 deg/s of roll rate, about
  // 10 ms wide; experiments/scripts/mocap_swing_path.py). The prototype's DLPF-0 point samples
  // at 100 Hz alias it into a net velocity and attitude error at every footfall, which the first
  // ZUPT pulls back: the real walks' hook (the true foot path has none: 0.5 mm of backward travel
  // per stride in gaitmap's motion capture). Each strike rings with its own frequency, phase and
  // amplitudes, normal with these sd on the foot's axes (x forward, y left, z up), set so that
  // 9IEZ's signed ED, its hook, per-stride peak |a| and the stance height of floor.level + RTS
  // on simulated unclipped walks land in the real walks' ranges (docs/results/simulator.md; a vertical ring of
  // 1.2 g puts that height at 30 mm, against 4-20 mm on the real walks).
  Triple shock_accel_sd_g{1.0, 0.2, 0.4};     ///< ring specific-force amplitude sd [g]
  Triple shock_gyro_sd_dps{0.0, 300.0, 0.0};  ///< ring rate amplitude sd, the box rocking in pitch [deg/s]
  double shock_hz_min = 40.0;                 ///< ring frequency, uniform in [min, max] [Hz]
  double shock_hz_max = 100.0;
  double shock_width_ms = 8.0;  ///< sigma of the Gaussian window exp(-t^2/sigma^2) [ms]
  bool errors = true;           ///< false: ideal sensor (no mounting errors beyond the box, no noise)
};
inline constexpr SensorSettings kDefaultSensor{};

/// Errors drawn for one IMU on one walk (SI; matrices act on foot-frame-free body readings).
struct ImuErrors {
  engine::Mat3 C_fb = engine::Mat3::Identity();          ///< body-to-foot rotation (box and device tilt)
  engine::Mat3 accel_matrix = engine::Mat3::Identity();  ///< I + scale + cross-axis
  engine::Mat3 gyro_matrix = engine::Mat3::Identity();
  engine::Vec3 accel_offset = engine::Vec3::Zero();        ///< [m/s^2]
  engine::Vec3 gyro_bias = engine::Vec3::Zero();           ///< turn-on bias [rad/s]
  engine::Mat3 gyro_g_sensitivity = engine::Mat3::Zero();  ///< [rad/s per m/s^2]
  double gyro_drift_rw = 0.0;                              ///< [rad/s/sqrt(s)]
  engine::Vec3 accel_noise = engine::Vec3::Zero();         ///< per-sample sd [m/s^2]
  double gyro_noise = 0.0;                                 ///< per-sample sd [rad/s]
};

/// Box orientation on the foot shared by both IMUs of a walk, then each device's errors.
engine::Mat3 draw_box(const SensorSettings& s, Rng& rng);
ImuErrors draw_errors(const SensorSettings& s, const engine::Mat3& C_f_box, int imu, Rng& rng);

/// Timestamps of the polled samples: 10 ms steps, a few late ones, no catch-up [ms].
std::vector<std::int64_t> draw_timestamps(const SensorSettings& s, double duration_s, Rng& rng);

/// One heel strike's ring of the box against the foot: displacement (and angle)
/// g(t) sin(2 pi hz (t - t_s) + phase) with g = exp(-(t - t_s)^2 / sigma^2), scaled so that the
/// acceleration (and rate) amplitude is f_amp (w_amp). Velocity and angle return to zero, so the
/// box's path is the foot's; only a sampler too slow for the ring sees a net velocity change.
struct StrikeShock {
  double t_s = 0.0;                           ///< centre [s]
  double hz = 100.0;                          ///< [Hz]
  double phase = 0.0;                         ///< [rad]
  double sigma_s = 0.008;                     ///< [s]
  engine::Vec3 f_amp = engine::Vec3::Zero();  ///< foot frame [m/s^2]
  engine::Vec3 w_amp = engine::Vec3::Zero();  ///< foot frame [rad/s]
};
/// One shock per stride at its heel strike (none for an ideal sensor or zero amplitudes).
std::vector<StrikeShock> draw_shocks(const FootPath& path, const SensorSettings& s, Rng& rng);
/// The shocks' specific force and rate at time t, foot frame.
engine::Vec3 shock_force(const std::vector<StrikeShock>& shocks, double t);
engine::Vec3 shock_rate(const std::vector<StrikeShock>& shocks, double t);

/// The foot's specific force and rate as the sensor's DLPF delivers them at the sample times
/// (foot frame), and the true position there; shared by the two IMUs of a box.
struct MotionSamples {
  std::vector<engine::Vec3> f_force, f_omega, n_pos;
};
/// With s.errors false there is no gyro group delay at DLPF_CFG 0 (ideal sensor).
/// `shocks` (the box's ring, draw_shocks) add to the foot's motion before the DLPF.
MotionSamples sample_motion(const FootPath& path, const std::vector<double>& t_s, const SensorSettings& s,
                            const std::vector<StrikeShock>& shocks = {});

/// Readings of one IMU at the given times (seconds from the start of the motion), in SI,
/// before quantisation. `rng` drives the noise and the bias drift.
engine::ImuSeries sense(const MotionSamples& m, const std::vector<double>& t_s, const ImuErrors& e,
                        const SensorSettings& s, Rng& rng);
inline engine::ImuSeries sense(const FootPath& path, const std::vector<double>& t_s, const ImuErrors& e,
                               const SensorSettings& s, Rng& rng) {
  return sense(sample_motion(path, t_s, s), t_s, e, s, rng);
}

/// SI reading to raw counts with the configuration's LSB (docs/methods/mpu6050.md s2), clipped last.
std::array<std::int32_t, 6> to_counts(const engine::ImuSample& x, engine::RangeConfig config);

}  // namespace pdr::datasets::sim
