#pragma once
// Measurement models: what a stance tells the error-state filter.
#include "engine/filters/error_state.hpp"

namespace pdr::engine {

/// A measurement model: residual z, its Jacobian H (z = H dx + noise) and noise variances.
template <int N, int M>
struct Measurement {
  Eigen::Matrix<double, M, N> H = Eigen::Matrix<double, M, N>::Zero();
  VecN<M> r_diag = VecN<M>::Zero();
  VecN<M> z = VecN<M>::Zero();
};

/// The dense form of a selection measurement.
template <int N, int M>
Measurement<N, M> dense(const SelectionMeasurement<N, M>& s) {
  Measurement<N, M> m;
  m.H = s.H();
  m.r_diag = s.r_diag;
  m.z = s.z;
  return m;
}

/// ZUPT (eqs. 13-15): at stance the velocity is zero, so the estimate itself is the error;
/// H selects dv.
template <class L>
SelectionMeasurement<L::kSize, 3> zupt_selection(const Vec3& n_vel, double sigma_vel) {
  SelectionMeasurement<L::kSize, 3> m;
  m.index = {L::kVel, L::kVel + 1, L::kVel + 2};
  m.r_diag.setConstant(sigma_vel * sigma_vel);
  m.z = n_vel;
  return m;
}

/// ZUPT + ZARU (eq. 29): at stance velocity and angular rate are zero; the rate residual
/// w - b_w is the gyro-bias error (truth minus estimate), so H picks dv and +db_w.
template <class L>
SelectionMeasurement<L::kSize, 6> zupt_zaru_selection(const Vec3& n_vel, const Vec3& b_omega_corrected,
                                                      double sigma_vel, double sigma_rate) {
  static_assert(L::kHasBiases, "ZARU needs a gyro-bias state");
  SelectionMeasurement<L::kSize, 6> m;
  m.index = {L::kVel, L::kVel + 1, L::kVel + 2, L::kGyroBias, L::kGyroBias + 1, L::kGyroBias + 2};
  m.r_diag << Vec3::Constant(sigma_vel * sigma_vel), Vec3::Constant(sigma_rate * sigma_rate);
  m.z << n_vel, b_omega_corrected;
  return m;
}

/// Level floor: on a flat floor the foot's height at every stance equals that of the first
/// stance, so the estimate minus that height is the height error; H picks dp_z. Off by default:
/// only for walks on one level (stairs, ramps and hills break it).
template <class L>
SelectionMeasurement<L::kSize, 1> level_floor_selection(double height_above_first_stance, double sigma_height) {
  SelectionMeasurement<L::kSize, 1> m;
  m.index = {L::kPos + 2};
  m.r_diag.setConstant(sigma_height * sigma_height);
  m.z.setConstant(height_above_first_stance);
  return m;
}

/// Dense forms of the two (same models).
template <class L>
Measurement<L::kSize, 3> zupt(const Vec3& n_vel, double sigma_vel) {
  return dense(zupt_selection<L>(n_vel, sigma_vel));
}
template <class L>
Measurement<L::kSize, 6> zupt_zaru(const Vec3& n_vel, const Vec3& b_omega_corrected, double sigma_vel,
                                   double sigma_rate) {
  return dense(zupt_zaru_selection<L>(n_vel, b_omega_corrected, sigma_vel, sigma_rate));
}

}  // namespace pdr::engine
