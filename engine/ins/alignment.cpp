#include "engine/ins/alignment.hpp"

#include <cmath>

namespace pdr::engine {

Mat3 euler_to_C_nb(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Mat3 C;
  C << cp * cy, (sr * sp * cy) - (cr * sy), (cr * sp * cy) + (sr * sy),  //
      cp * sy, (sr * sp * sy) + (cr * cy), (cr * sp * sy) - (sr * cy),   //
      -sp, sr * cp, cr * cp;
  return C;
}

Alignment align_static(const ImuSeries& imu, const AlignmentSettings& s) {
  const auto n = static_cast<std::size_t>(s.samples);
  Vec3 f_sum = Vec3::Zero(), w_sum = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    f_sum += imu[k].b_f;
    w_sum += imu[k].b_omega;
  }
  const double count = static_cast<double>(n);
  const Vec3 a0 = f_sum / count;
  Alignment a;
  if (s.gyro_bias_from_rest) a.b_gyro = w_sum / count;
  a.pitch = -std::asin(a0.x() / s.gravity);
  // Plain atan, as the reference, for a sensor whose z points up at rest; a z-down mount
  // (PyShoe's VICON trials, pyshoe-vicon README) needs the roll near 180 degrees, which only
  // atan2 gives. Both agree wherever a0.z() > 0 (and a recording without any force stays NaN).
  a.roll = a0.z() < 0.0 ? std::atan2(a0.y(), a0.z()) : std::atan(a0.y() / a0.z());
  a.yaw = 0.0;
  a.C_nb = euler_to_C_nb(a.roll, a.pitch, a.yaw);
  return a;
}

}  // namespace pdr::engine
