#pragma once
// gaitmap's ShoeZuptDetector (mad-lab-fau/gaitmap, zupt_detection/_moving_window_zupt_detector.py
// and utils/static_moment_detection.py), as its code runs: docs/methods/gaitmap-rts.md
// "The ZUPT detector". It differs from PyShoe's SHOE (engine/stance/zv_detectors.hpp) in three ways
// that each move the ZUPTs: the gravity direction is the mean of the whole recording, windows
// overlap (a sample is at rest when any static window holds it), and only full windows count.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/ins/mpu6050.hpp"
#include "engine/types.hpp"

namespace pdr::engine {

struct GaitmapZuptSettings {
  double window_s = 0.15;        ///< window length [s]
  double overlap = 0.5;          ///< window overlap [fraction of the window]
  double acc_variance = 3.5e-9;  ///< accelerometer noise variance [m^2/s^4]
  double gyr_variance =
      1.3e-7 * kRadPerDeg * kRadPerDeg;  ///< gyro noise variance [rad^2/s^2] (gaitmap: 1.3e-7 deg^2/s^2)
  double gravity = 9.81;                 ///< gaitmap's GRAV [m/s^2]
};
inline constexpr GaitmapZuptSettings kDefaultGaitmapZupt{};
/// gaitmap's inactive_signal_threshold default (dimensionless, the statistic's unit).
inline constexpr double kGaitmapDefaultThreshold = 2310129700.0;

/// Window length and overlap in samples, from seconds as gaitmap rounds them (Python's round,
/// half to even).
struct GaitmapWindow {
  int length = 0;
  int overlap = 0;
};
GaitmapWindow gaitmap_window(const GaitmapZuptSettings& s, double dt);

/// Per-sample ZUPT flags (1 = at rest) at threshold G; `failure` names a window gaitmap refuses.
struct GaitmapZupts {
  std::vector<std::uint8_t> zupt;
  std::string failure;
};
GaitmapZupts detect_gaitmap_zupts(const ImuSeries& imu, const GaitmapZuptSettings& s, double threshold, double dt);

}  // namespace pdr::engine
