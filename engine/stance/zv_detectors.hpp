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

/// The adaptive detector's split of a recording's own statistic (docs/methods/adaptive-detector.md
/// "Threshold from the recording"): Otsu's two-class split of log10 T over the samples with
/// T > 0, so a rescaled statistic (another unit, other noise sigmas) moves the split with it.
struct AdaptiveSplit {
  double threshold = 0.0;        ///< G in the statistic's unit: stance if T < G
  double separation_dec = 0.0;   ///< mean log10 T of the upper class minus the lower [decades]
  double stance_fraction = 0.0;  ///< share of the samples below G [1]
  bool two_classes = false;      ///< false: fewer than two distinct positive values
};
/// offset_dec shifts the split by that many decades (one value for every recording).
AdaptiveSplit adaptive_split(const std::vector<double>& statistic, double offset_dec);

/// The gait's own threshold (docs/methods/adaptive-detector.md "Threshold from the strides"):
/// the stride period P is the lag in [min_period_s, max_period_s] where the autocorrelation of
/// log10 T peaks; every window of P (stepped by P/2) holds one stance, so its minimum is that
/// stance's level; G = 10^(quantile of those minima + offset_dec). T = 0 counts as the smallest
/// positive value; `dt` is the sample step [s]. 0 when no value is positive.
struct StrideThreshold {
  double threshold = 0.0;   ///< G in the statistic's unit
  double period_s = 0.0;    ///< the stride period found [s]
  std::size_t windows = 0;  ///< stride windows whose minima were taken
};
StrideThreshold stride_threshold(const std::vector<double>& statistic, double dt, double quantile, double offset_dec,
                                 double min_period_s = 0.4, double max_period_s = 2.5);

/// zv[n] = T[n] < G (strict, docs/methods/pyshoe.md s5).
std::vector<std::uint8_t> labels_below(const std::vector<double>& statistic, double threshold);

}  // namespace pdr::engine
