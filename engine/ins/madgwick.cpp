#include "engine/ins/madgwick.hpp"

#include <cmath>

namespace pdr::engine {

Vec4 madgwick_update(const Vec4& q, const Vec3& w, const Vec3& f, double beta, double dt) {
  const double q0 = q[0], q1 = q[1], q2 = q[2], q3 = q[3];
  // Rate of change from the gyroscope: 1/2 q (x) [0, w].
  const Vec4 q_dot_w(0.5 * (-q1 * w.x() - q2 * w.y() - q3 * w.z()), 0.5 * (q0 * w.x() + q2 * w.z() - q3 * w.y()),
                     0.5 * (q0 * w.y() - q1 * w.z() + q3 * w.x()), 0.5 * (q0 * w.z() + q1 * w.y() - q2 * w.x()));
  const Vec4 a_q = q + q_dot_w * dt;  // the step without the gradient
  const double f_sq = f.squaredNorm();
  if (!(f_sq > 0.0) || beta == 0.0) return a_q / a_q.norm();
  const Vec3 a = f / std::sqrt(f_sq);  // does not depend on q: off the q_k -> q_k+1 chain
  // Gradient J^T e of e = q* (x) [0,0,0,1] (x) q - a (Madgwick 2010, eqs. 25-26).
  const Vec4 grad(4.0 * q0 * q2 * q2 + 2.0 * q2 * a.x() + 4.0 * q0 * q1 * q1 - 2.0 * q1 * a.y(),
                  4.0 * q1 * q3 * q3 - 2.0 * q3 * a.x() + 4.0 * q0 * q0 * q1 - 2.0 * q0 * a.y() - 4.0 * q1 +
                      8.0 * q1 * q1 * q1 + 8.0 * q1 * q2 * q2 + 4.0 * q1 * a.z(),
                  4.0 * q0 * q0 * q2 + 2.0 * q0 * a.x() + 4.0 * q2 * q3 * q3 - 2.0 * q3 * a.y() - 4.0 * q2 +
                      8.0 * q2 * q1 * q1 + 8.0 * q2 * q2 * q2 + 4.0 * q2 * a.z(),
                  4.0 * q1 * q1 * q3 - 2.0 * q1 * a.x() + 4.0 * q2 * q2 * q3 - 2.0 * q2 * a.y());
  const double g_sq = grad.squaredNorm();
  if (!(g_sq > 0.0)) return a_q / a_q.norm();
  // out = a_q - c grad with c = beta dt / |grad|. Its norm follows from |a_q|^2 and a_q . grad,
  // which are computed beside |grad|, so only two square roots stay on the chain.
  const double c = beta * dt / std::sqrt(g_sq);
  const double out_sq = a_q.squaredNorm() - 2.0 * c * a_q.dot(grad) + c * c * g_sq;
  return (a_q - c * grad) / std::sqrt(out_sq);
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
