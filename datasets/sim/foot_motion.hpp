#pragma once
// Foot motion of one walk: a smooth pose of the sensor point and the foot's orientation as
// functions of time (simulator.md "What the simulator must do"). Every quantity is written once
// over Jet, so velocity, acceleration and angular rate are exact derivatives of the pose.
//
// Foot frame f: x forward along the foot, y left, z up; with the foot flat on level ground
// C_nf = Rz(yaw). A stride's motion window runs from the end of one foot-flat to the start of
// the next; inside it the foot pose is
//   C_nf = Rz(psi) Ry(theta) Rx(phi),
//   n_pos = O + Rz(psi) (Ry(theta) Rx(phi) - I) rho,
// where O moves the stance point from one footprint to the next (plus lift and the heel-strike
// impact), theta > 0 is toe-down (heel-off about the toe, lever rho_toe), theta < 0 toe-up
// (heel strike and loading about the heel, lever rho_heel), rho blends from toe to heel in
// mid-swing.
#include <array>
#include <vector>

#include "engine/types.hpp"

namespace pdr::datasets::sim {

/// Shape of one stride's motion window; times are fractions of the window.
struct StrideShape {
  double toe_off_pitch = 0.0;      ///< toe-down pitch reached at toe-off [rad]
  double heel_strike_pitch = 0.0;  ///< toe-up pitch at heel strike [rad]
  double roll = 0.0;               ///< swing roll amplitude [rad]
  double swing_yaw = 0.0;          ///< swing yaw excursion [rad]
  double lift = 0.0;               ///< extra lift of the stance point in swing [m]
  double impact = 0.0;             ///< heel-strike transient acceleration amplitude [m/s^2]
  double impact_hz = 30.0;         ///< transient frequency [Hz]
  double impact_sigma = 0.01;      ///< transient Gaussian width [s]
  double turn_start = 0.2;         ///< heading change window start (fraction)
  double turn_end = 0.9;           ///< heading change window end (fraction)
};

/// One stride: motion window [t_start, t_start + duration], then foot-flat at `to`.
struct Stride {
  double t_start = 0.0;   ///< [s]
  double duration = 0.0;  ///< motion window [s]
  engine::Vec3 from = engine::Vec3::Zero();  ///< stance position of the sensor point before [m]
  engine::Vec3 to = engine::Vec3::Zero();    ///< ... and after [m]
  double yaw_from = 0.0;  ///< foot heading during the foot-flat before [rad]
  double yaw_to = 0.0;    ///< ... and after [rad]
  StrideShape shape;
};

/// The whole walk's foot motion.
struct FootPath {
  std::vector<Stride> strides;     ///< in time order, non-overlapping
  double duration = 0.0;           ///< total recording time, standing included [s]
  double gravity = 9.81;           ///< g of the truth [m/s^2]
  std::array<double, 3> lever_toe{-0.15, 0.0, 0.07};   ///< sensor point minus toe, foot frame [m]
  std::array<double, 3> lever_heel{0.10, 0.0, 0.07};   ///< sensor point minus heel [m]
};

/// Exact kinematics of the sensor point at one instant.
struct FootKinematics {
  engine::Vec3 n_pos = engine::Vec3::Zero();    ///< [m]
  engine::Vec3 n_vel = engine::Vec3::Zero();    ///< [m/s]
  engine::Vec3 n_acc = engine::Vec3::Zero();    ///< [m/s^2]
  engine::Mat3 C_nf = engine::Mat3::Identity(); ///< foot-to-navigation rotation
  engine::Vec3 f_omega = engine::Vec3::Zero();  ///< angular rate in the foot frame, vee(C^T dC/dt) [rad/s]
  engine::Vec3 f_force = engine::Vec3::Zero();  ///< specific force C^T (a + [0,0,g]) [m/s^2]
};

/// Evaluates the motion at time t (seconds from the start of the recording). Strides are
/// looked up by binary search, so any order of times is fine.
FootKinematics evaluate(const FootPath& path, double t);

/// Horizontal path length of the sensor point, by summing |dp| over samples at period dt [m].
double horizontal_path_length(const FootPath& path, double dt);

}  // namespace pdr::datasets::sim
