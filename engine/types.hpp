#pragma once
// Basic types shared by every engine unit. Frames: b = sensor body (axes as recorded),
// n = navigation (z up). Units are SI unless a name says otherwise.
#include <Eigen/Core>
#include <vector>

namespace pdr::engine {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec4 = Eigen::Vector4d;

/// One IMU reading: specific force [m/s^2] and angular rate [rad/s] in the body frame.
struct ImuSample {
  double t_s = 0.0;  ///< timestamp [s]
  Vec3 b_f = Vec3::Zero();
  Vec3 b_omega = Vec3::Zero();
};

using ImuSeries = std::vector<ImuSample>;

/// Cross-product (skew-symmetric) matrix: skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

}  // namespace pdr::engine
