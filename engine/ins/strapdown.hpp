#pragma once
// Strapdown mechanization, paper eqs. (5)-(8) with the reference's trapezoidal integration
// (docs/methods/iez-filters.md s4).
#include "engine/types.hpp"

namespace pdr::engine {

/// Eq. (5): C_k = C_{k-1} (2I + Omega dt)(2I - Omega dt)^-1, Omega = skew(w), w in rad/s.
Mat3 rotation_update(const Mat3& C_nb_prev, const Vec3& b_omega, double dt);

/// Eq. (17): C = (2I + A)(2I - A)^-1 C with A = -skew(dphi): removes a small attitude error.
Mat3 attitude_correction(const Mat3& C_nb, const Vec3& dphi);

/// Navigation state carried from one sample to the next.
struct NavState {
  Mat3 C_nb = Mat3::Identity();
  Vec3 n_vel = Vec3::Zero();  ///< [m/s]
  Vec3 n_pos = Vec3::Zero();  ///< [m]
  Vec3 n_f = Vec3::Zero();    ///< specific force in n of the previous step, gravity included [m/s^2]
};

/// Trapezoidal velocity and position update given this step's rotation C_nb (already
/// propagated) and bias-corrected specific force; returns f^n_k = 1/2 (C_k + C_{k-1}) f.
Vec3 integrate_step(NavState& nav, const Mat3& C_nb_new, const Vec3& b_f, double dt, double gravity);

}  // namespace pdr::engine
