#pragma once
// Is a recording what an IMU on a foot would read, in the units the loader assumed? A few
// figures of the samples (SI after loading) against physical bounds, so a wrong unit or an
// empty column is named with its measured value instead of giving a number: gravity at rest
// (about 9.81 m/s^2 for any accelerometer in m/s^2) and the gyroscope's peak (a walking foot
// turns at up to about 15 rad/s; no MEMS gyroscope measures beyond about 35 rad/s). Pure: the
// caller prints the warnings (docs/usage/bad-input.md, section "Plausibility").
#include <string>
#include <vector>

#include "engine/types.hpp"

namespace pdr::datasets {

struct PlausibilitySettings {
  double g = 9.81;                    ///< expected specific force at rest [m/s^2]
  double rest_window_s = 0.5;         ///< the stillest window this long gives the rest reading [s]
  double rest_tolerance = 0.15;       ///< rest reading within g (1 +- this) [1]
  double no_gravity_mps2 = 0.01;      ///< every sample below this: no accelerometer data at all [m/s^2]
  double gyro_peak_max_radps = 40.0;  ///< above: beyond any MEMS range (2000 deg/s = 34.9 rad/s) [rad/s]
  double gyro_peak_min_radps = 0.5;   ///< below while the foot moves: a rate scaled down [rad/s]
  double moving_accel_mps2 = 5.0;     ///< the foot moves when |f| departs from rest by this [m/s^2]
};
inline constexpr PlausibilitySettings kDefaultPlausibility{};

struct Plausibility {
  double rest_accel_mps2 = 0.0;       ///< mean |f| over the stillest window
  double max_accel_mps2 = 0.0;        ///< largest |f| of any sample
  double peak_gyro_radps = 0.0;       ///< largest |omega| of any sample
  std::vector<std::string> warnings;  ///< each with its figure and the likely cause
  std::string error;                  ///< non-empty: nothing can run on this recording
};

/// The figures and findings for `samples` (timestamps give the window length; fewer than two
/// samples: no finding).
Plausibility assess_plausibility(const engine::ImuSeries& samples,
                                 const PlausibilitySettings& s = kDefaultPlausibility);

}  // namespace pdr::datasets
