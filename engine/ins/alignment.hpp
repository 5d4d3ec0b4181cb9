#pragma once
// Initial (static) alignment, reference semantics (docs/methods/iez-filters.md s2).
#include "engine/types.hpp"

namespace pdr::engine {

struct AlignmentSettings {
  int samples = 200;                ///< leading samples the foot stands still [samples]
  double gravity = 9.81;            ///< g used for pitch = -asin(a0.x / g) [m/s^2]
  bool gyro_bias_from_rest = true;  ///< b_w = mean gyro over the window (reference); else 0
};
inline constexpr AlignmentSettings kDefaultAlignment{};

struct Alignment {
  Mat3 C_nb = Mat3::Identity();               ///< body-to-navigation rotation at sample 0
  Vec3 b_gyro = Vec3::Zero();                 ///< gyro bias [rad/s]
  Vec3 b_accel = Vec3::Zero();                ///< accelerometer bias [m/s^2] (0 in the reference)
  double roll = 0.0, pitch = 0.0, yaw = 0.0;  ///< [rad]
};

/// C_b^n = Rz(yaw) Ry(pitch) Rx(roll) (the paper's eq. (22), printed garbled).
Mat3 euler_to_C_nb(double roll, double pitch, double yaw);

/// Requires imu.size() >= s.samples (checked by the caller, which reports the failure).
Alignment align_static(const ImuSeries& imu, const AlignmentSettings& s);

}  // namespace pdr::engine
