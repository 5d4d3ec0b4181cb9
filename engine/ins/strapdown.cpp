#include "engine/ins/strapdown.hpp"

namespace pdr::engine {

namespace {
// (2I + A)(2I - A)^-1 for A = skew(a) in closed form (the Cayley transform of A/2): since
// A^3 = -|a|^2 A, it equals I + k (2A + A^2) with k = 2 / (4 + |a|^2) and A^2 = a a^T - |a|^2 I.
// Same matrix as eq. (5) up to rounding, without a general 3x3 inverse.
Mat3 pade_rotation(const Vec3& a) {
  const double aa = a.squaredNorm();
  const double k = 2.0 / (4.0 + aa);
  // I + k (2A + A^2), A^2 = a a^T - aa I
  Mat3 R = (k * a) * a.transpose();
  R.diagonal().array() += 1.0 - k * aa;
  const Vec3 s = (2.0 * k) * a;
  R(0, 1) -= s.z();
  R(1, 0) += s.z();
  R(0, 2) += s.y();
  R(2, 0) -= s.y();
  R(1, 2) -= s.x();
  R(2, 1) += s.x();
  return R;
}
}  // namespace

Mat3 rotation_update(const Mat3& C_nb_prev, const Vec3& b_omega, double dt) {
  return C_nb_prev * pade_rotation(b_omega * dt);  // Omega dt = skew(w dt)
}

Mat3 attitude_correction(const Mat3& C_nb, const Vec3& dphi) {
  return pade_rotation(-dphi) * C_nb;  // A = -skew(dphi) = skew(-dphi)
}

Vec3 integrate_step(NavState& nav, const Mat3& C_nb_new, const Vec3& b_f, double dt, double gravity) {
  const Vec3 g(0.0, 0.0, gravity);
  const Vec3 n_f = 0.5 * (C_nb_new + nav.C_nb) * b_f;
  const Vec3 n_vel = nav.n_vel + ((n_f - g) + (nav.n_f - g)) * dt / 2.0;
  nav.n_pos = nav.n_pos + (n_vel + nav.n_vel) * dt / 2.0;
  nav.n_vel = n_vel;
  nav.n_f = n_f;
  nav.C_nb = C_nb_new;
  return n_f;
}

}  // namespace pdr::engine
