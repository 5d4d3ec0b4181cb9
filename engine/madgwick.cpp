#include "engine/madgwick.hpp"

#include <cmath>

namespace pdr::engine {

Vec4 madgwick_update(const Vec4& q, const Vec3& w, const Vec3& f, double beta, double dt) {
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  // Rate of change from the gyroscope: 1/2 q (x) [0, w].
  Vec4 q_dot(0.5 * (-q1 * w.x() - q2 * w.y() - q3 * w.z()),
             0.5 * (q0 * w.x() + q2 * w.z() - q3 * w.y()),
             0.5 * (q0 * w.y() - q1 * w.z() + q3 * w.x()),
             0.5 * (q0 * w.z() + q1 * w.y() - q2 * w.x()));
  const double f_norm = f.norm();
  if (f_norm > 0.0 && beta != 0.0) {
    const Vec3 a = f / f_norm;
    // Gradient J^T e of e = q* (x) [0,0,0,1] (x) q - a (Madgwick 2010, eqs. 25-26).
    const Vec4 grad(4.0 * q0 * q2 * q2 + 2.0 * q2 * a.x() + 4.0 * q0 * q1 * q1 - 2.0 * q1 * a.y(),
                    4.0 * q1 * q3 * q3 - 2.0 * q3 * a.x() + 4.0 * q0 * q0 * q1 - 2.0 * q0 * a.y() -
                        4.0 * q1 + 8.0 * q1 * q1 * q1 + 8.0 * q1 * q2 * q2 + 4.0 * q1 * a.z(),
                    4.0 * q0 * q0 * q2 + 2.0 * q0 * a.x() + 4.0 * q2 * q3 * q3 - 2.0 * q3 * a.y() -
                        4.0 * q2 + 8.0 * q2 * q1 * q1 + 8.0 * q2 * q2 * q2 + 4.0 * q2 * a.z(),
                    4.0 * q1 * q1 * q3 - 2.0 * q1 * a.x() + 4.0 * q2 * q2 * q3 - 2.0 * q2 * a.y());
    const double g_norm = grad.norm();
    if (g_norm > 0.0) q_dot -= beta * grad / g_norm;
  }
  const Vec4 out = q + q_dot * dt;
  return out / out.norm();
}

Mat3 quat_to_C_nb(const Vec4& q) {
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  Mat3 C;
  C << q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2.0 * (q1 * q2 - q0 * q3), 2.0 * (q1 * q3 + q0 * q2),
      2.0 * (q1 * q2 + q0 * q3), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2.0 * (q2 * q3 - q0 * q1),
      2.0 * (q1 * q3 - q0 * q2), 2.0 * (q2 * q3 + q0 * q1), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3;
  return C;
}

Vec4 C_nb_to_quat(const Mat3& C) {
  // Shepperd's method: divide by the largest of the four candidates for stability.
  const double tr = C.trace();
  Vec4 q;
  if (tr > C(0, 0) && tr > C(1, 1) && tr > C(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + tr);
    q << 0.25 * s, (C(2, 1) - C(1, 2)) / s, (C(0, 2) - C(2, 0)) / s, (C(1, 0) - C(0, 1)) / s;
  } else if (C(0, 0) > C(1, 1) && C(0, 0) > C(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + C(0, 0) - C(1, 1) - C(2, 2));
    q << (C(2, 1) - C(1, 2)) / s, 0.25 * s, (C(0, 1) + C(1, 0)) / s, (C(0, 2) + C(2, 0)) / s;
  } else if (C(1, 1) > C(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + C(1, 1) - C(0, 0) - C(2, 2));
    q << (C(0, 2) - C(2, 0)) / s, (C(0, 1) + C(1, 0)) / s, 0.25 * s, (C(1, 2) + C(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + C(2, 2) - C(0, 0) - C(1, 1));
    q << (C(1, 0) - C(0, 1)) / s, (C(0, 2) + C(2, 0)) / s, (C(1, 2) + C(2, 1)) / s, 0.25 * s;
  }
  if (q[0] < 0.0) q = -q;
  return q / q.norm();
}

}  // namespace pdr::engine
