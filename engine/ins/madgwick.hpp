#pragma once
// Madgwick's IMU orientation filter (Madgwick 2010; the paper's ref. [10], eq. (26)).
// Quaternions are scalar-first [q0 q1 q2 q3] with v^n = q (x) v^b (x) q*.
#include "engine/types.hpp"

namespace pdr::engine {

struct MadgwickSettings {
  double beta = 0.033;    ///< gradient-descent gain [rad/s]
  bool feedback = false;  ///< feed the EKF attitude correction back into q
};
inline constexpr MadgwickSettings kDefaultMadgwick{};

/// q + (1/2 q (x) [0, w] - beta grad/|grad|) dt, normalised; the gradient step is skipped
/// when the accelerometer (or the gradient) is zero.
Vec4 madgwick_update(const Vec4& q, const Vec3& b_omega, const Vec3& b_f, double beta, double dt);

/// Eq. (25): the body-to-navigation rotation of q.
Mat3 quat_to_C_nb(const Vec4& q);
/// Inverse of quat_to_C_nb with q0 >= 0.
Vec4 C_nb_to_quat(const Mat3& C_nb);

}  // namespace pdr::engine
