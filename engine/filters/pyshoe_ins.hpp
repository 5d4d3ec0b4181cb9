#pragma once
// PyShoe's INS (utiasSTARS/pyshoe INS.baseline and geometry_helpers), docs/methods/pyshoe.md s3-s4: the
// filter given the stance labels. Kept apart from the registry entry (algorithms/pyshoe.cpp)
// so the tests and the benchmark reach its pieces.
#include <cstdint>
#include <vector>

#include "engine/algorithm.hpp"
#include "engine/ins/mpu6050.hpp"  // kPi
#include "engine/types.hpp"

namespace pdr::engine {

struct PyshoeInsSettings {
  double dt = 1.0 / 200.0;                ///< T [s] (s4.1)
  double gravity = 9.8029;                ///< g [m/s^2]
  double sigma_accel = 0.5;               ///< Q accelerometer noise [m/s^2]
  double sigma_gyro = 0.5 * kPi / 180.0;  ///< Q gyro noise [rad/s]
  double sigma_zupt = 0.01;               ///< R = sigma^2 I [m/s]
  int init_samples = 20;                  ///< roll and pitch from their mean accelerometer (s4.2)
  bool smoother_rts = false;  ///< offline: fixed-interval RTS smoothing after the forward pass (rts_smoother.hpp)
};
inline constexpr PyshoeInsSettings kDefaultPyshoeIns{};

/// Error-state indices (s4): position, velocity, attitude (small rotation), z-down frame.
inline constexpr int kPyPos = 0, kPyVel = 3, kPyAtt = 6, kPyStates = 9;

/// s3 quat -> matrix, q = (w, x, y, z), tolerating a non-unit q.
Mat3 pyshoe_quat_to_matrix(const Vec4& q);
/// s3 matrix -> quat, Bar-Itzhack's closest quaternion: the eigenvector of the largest
/// eigenvalue of K/3, w >= 0. `hint` (a quaternion near the answer) seeds a shifted power
/// iteration that converges to rounding in 2-3 steps; when it does not, Eigen's
/// SelfAdjointEigenSolver on the 4x4 decides. Same eigenvector either way (tests/engine).
Vec4 pyshoe_matrix_to_quat(const Mat3& M, const Vec4& hint);
/// The same with Eigen's SelfAdjointEigenSolver only (the spec's route, for tests).
Vec4 pyshoe_matrix_to_quat_eigen(const Mat3& M);

/// The filter on `imu` with `zv` (one label per sample; zv[0] unused). n_pos and diag.n_vel in
/// the engine's right-handed z-up frame: (x, -y, -z) of PyShoe's z-down state. With
/// smoother_rts, both are the RTS-smoothed ones (the forward pass is the filter unchanged; the
/// replay logs 48 bytes per sample plus a 648-byte checkpoint every 64 samples).
RunResult run_pyshoe_ins(const ImuSeries& imu, const std::vector<std::uint8_t>& zv, const PyshoeInsSettings& s);

}  // namespace pdr::engine
