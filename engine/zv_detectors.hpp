#pragma once
// PyShoe's zero-velocity detectors (Wagstaff, Peretroukhin and Kelly, utiasSTARS/pyshoe EKF.py
// compute_zv_lrt), as the code runs: docs/methods/pyshoe.md s5. Each returns the statistic T[n] per sample;
// the label is T[n] < G (labels_below). Block detectors use non-overlapping blocks of W from
// sample 0 and leave the last N mod W samples at T = 0 (stance for any G > 0: keep); MBGTD
// slides start-indexed windows and leaves the last W-1 samples at T = 1.
#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

/// SHOE: mean over the block of |a - g m/|m||^2 / var_a + |w|^2 / var_w (dimensionless).
std::vector<double> shoe_statistic(const ImuSeries& imu, int window, double var_a, double var_w, double gravity);
/// ARED: mean over the block of |w|^2 [rad^2/s^2].
std::vector<double> ared_statistic(const ImuSeries& imu, int window);
/// AMVD: mean over the block of |a - m|^2 [m^2/s^4].
std::vector<double> amvd_statistic(const ImuSeries& imu, int window);
/// MBGTD: max over splits s < t of the window of the normalised sum of |a_i - a_j| [m/s^2].
/// Each pairwise distance is computed once and reused by the W-1 windows that hold it; per
/// window the split sums are suffix/prefix sums: O(W^2) per sample instead of O(W^4).
std::vector<double> mbgtd_statistic(const ImuSeries& imu, int window);
/// VICON: speed of PyShoe's lagged moving average (width W, odd) of the truth positions,
/// differentiated with the timestamps [m/s]. `pos` has one row per IMU sample; t from imu.
std::vector<double> vicon_statistic(const std::vector<Vec3>& pos, const ImuSeries& imu, int window);

/// zv[n] = T[n] < G (strict, docs/methods/pyshoe.md s5).
std::vector<std::uint8_t> labels_below(const std::vector<double>& statistic, double threshold);

}  // namespace pdr::engine
