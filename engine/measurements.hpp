#pragma once
// Measurement models: what a stance tells the error-state filter.
#include "engine/error_state.hpp"

namespace pdr::engine {

/// A measurement model: residual z, its Jacobian H (z = H dx + noise) and noise variances.
template <int N, int M>
struct Measurement {
  Eigen::Matrix<double, M, N> H = Eigen::Matrix<double, M, N>::Zero();
  VecN<M> r_diag = VecN<M>::Zero();
  VecN<M> z = VecN<M>::Zero();
};

/// ZUPT (eqs. 13-15): at stance the velocity is zero, so the estimate itself is the error.
template <class L>
Measurement<L::kSize, 3> zupt(const Vec3& n_vel, double sigma_vel) {
  Measurement<L::kSize, 3> m;
  m.H.template block<3, 3>(0, L::kVel).setIdentity();
  m.r_diag.setConstant(sigma_vel * sigma_vel);
  m.z = n_vel;
  return m;
}

/// ZUPT + ZARU (eq. 29): at stance velocity and angular rate are zero; the rate residual
/// w - b_w is the gyro-bias error (truth minus estimate), so H picks +db_w.
template <class L>
Measurement<L::kSize, 6> zupt_zaru(const Vec3& n_vel, const Vec3& b_omega_corrected,
                                   double sigma_vel, double sigma_rate) {
  static_assert(L::kHasBiases, "ZARU needs a gyro-bias state");
  Measurement<L::kSize, 6> m;
  m.H.template block<3, 3>(0, L::kVel).setIdentity();
  m.H.template block<3, 3>(3, L::kGyroBias).setIdentity();
  m.r_diag << Vec3::Constant(sigma_vel * sigma_vel), Vec3::Constant(sigma_rate * sigma_rate);
  m.z << n_vel, b_omega_corrected;
  return m;
}

}  // namespace pdr::engine
