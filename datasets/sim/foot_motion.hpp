#pragma once
// Foot motion of one walk: a smooth pose of the sensor point and the foot's orientation as
// functions of time (docs/methods/simulator.md s3). Every quantity is written once
// over Jet, so velocity, acceleration and angular rate are exact derivatives of the pose.
//
// Foot frame f: x forward along the foot, y left, z up; with the foot flat on level ground
// C_nf = Rz(yaw). A stride runs from one foot flat to the next (stride phase u in [0, 1]); the
// foot's attitude relative to foot-flat follows the real walks' median stride (gait_template.hpp)
// with per-stride amplitudes:
//   M = Rz(a) Rz(psi) Ry(theta) Rx(phi) Rz(-a),   C_nf = Rz(heading) M,
//   n_pos = O + Rz(heading) (Rz(a) Ry(theta) Rz(-a) - I) rho,
// where a is the yaw of the frame the template was measured in (kTemplateYawDeg), O moves the
// stance point from one footprint to the next (plus lift and the heel-strike impact), and rho is the sensor point minus the pivot: the toe from heel-off to mid-swing, the
// heel from mid-swing through heel strike and loading. Only the pitch swings the sensor about
// the pivot; yaw and roll turn the foot about axes near the sensor.
#include <array>
#include <vector>

#include "engine/types.hpp"

namespace pdr::datasets::sim {

/// Heel strike: the centre of the impact transient, as a fraction of the stride.
inline constexpr double kHeelStrikePhase = 0.85;

/// Shape of one stride; times are fractions of the stride.
struct StrideShape {
  double pitch_scale = 1.0;  ///< multiplies the template's pitch [1]
  double roll_scale = 1.0;   ///< ... roll [1]
  double yaw_scale = 1.0;    ///< ... yaw [1]
  double lift = 0.0;         ///< extra lift of the stance point in swing [m]
  double swing_pace = 1.0;  ///< speed of the stance point's progression from mid-swing on, relative to the template [1]
  double impact = 0.0;      ///< heel-strike transient acceleration amplitude [m/s^2]
  double impact_roll = 0.0;    ///< heel-strike transient roll amplitude [rad]
  double toe_snap = 0.0;       ///< toe-off transient vertical acceleration amplitude [m/s^2]
  double impact_hz = 30.0;     ///< transient frequency [Hz]
  double impact_sigma = 0.01;  ///< transient Gaussian width [s]
  double turn_start = 0.5;     ///< heading change window start (fraction)
  double turn_end = 0.9;       ///< heading change window end (fraction)
};

/// One stride: [t_start, t_start + duration] from foot flat to foot flat, then at rest at `to`.
struct Stride {
  double t_start = 0.0;                      ///< [s]
  double duration = 0.0;                     ///< stride time [s]
  engine::Vec3 from = engine::Vec3::Zero();  ///< stance position of the sensor point before [m]
  engine::Vec3 to = engine::Vec3::Zero();    ///< ... and after [m]
  double yaw_from = 0.0;                     ///< foot heading during the foot-flat before [rad]
  double yaw_to = 0.0;                       ///< ... and after [rad]
  StrideShape shape;
};

/// The whole walk's foot motion.
struct FootPath {
  std::vector<Stride> strides;  ///< in time order, non-overlapping
  double duration = 0.0;        ///< total recording time, standing included [s]
  double gravity = 9.81;        ///< g of the truth [m/s^2]
  // The sensor sits on the forefoot: the real ZUPT path does not rise before the toe-off peak
  // (a short lever to the toe joint).
  std::array<double, 3> lever_toe{-0.06, 0.0, 0.05};  ///< sensor point minus toe joint, foot frame [m]
  std::array<double, 3> lever_heel{0.10, 0.0, 0.05};  ///< sensor point minus heel [m]
};

/// Exact kinematics of the sensor point at one instant.
struct FootKinematics {
  engine::Vec3 n_pos = engine::Vec3::Zero();     ///< [m]
  engine::Vec3 n_vel = engine::Vec3::Zero();     ///< [m/s]
  engine::Vec3 n_acc = engine::Vec3::Zero();     ///< [m/s^2]
  engine::Mat3 C_nf = engine::Mat3::Identity();  ///< foot-to-navigation rotation
  engine::Vec3 f_omega = engine::Vec3::Zero();   ///< angular rate in the foot frame, vee(C^T dC/dt) [rad/s]
  engine::Vec3 f_force = engine::Vec3::Zero();   ///< specific force C^T (a + [0,0,g]) [m/s^2]
};

/// Evaluates the motion at time t (seconds from the start of the recording). Strides are
/// looked up by binary search, so any order of times is fine.
FootKinematics evaluate(const FootPath& path, double t);

/// Horizontal path length of the sensor point, by summing |dp| over samples at period dt [m].
double horizontal_path_length(const FootPath& path, double dt);

}  // namespace pdr::datasets::sim
