#include "engine/strapdown.hpp"

#include <Eigen/LU>

namespace pdr::engine {

Mat3 rotation_update(const Mat3& C_nb_prev, const Vec3& b_omega, double dt) {
  const Mat3 omega_dt = skew(b_omega) * dt;
  const Mat3 two_i = 2.0 * Mat3::Identity();
  return C_nb_prev * (two_i + omega_dt) * (two_i - omega_dt).inverse();
}

Mat3 attitude_correction(const Mat3& C_nb, const Vec3& dphi) {
  const Mat3 a = -skew(dphi);
  const Mat3 two_i = 2.0 * Mat3::Identity();
  return (two_i + a) * (two_i - a).inverse() * C_nb;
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
