#pragma once
// Zero-velocity (stance) detector, paper eqs. (27)-(28), reference semantics (algorithms.md s.3).
#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

struct StanceDetectorSettings {
  double gyro_threshold = 0.6;  ///< |w| below this [rad/s] (raw rate, not bias-corrected)
  double accel_low = 9.0;       ///< |f| above this [m/s^2]
  double accel_high = 11.0;     ///< |f| below this [m/s^2]
  int window = 10;              ///< W of the two in-place window passes [samples]
};
inline constexpr StanceDetectorSettings kDefaultStanceDetector{};

/// numpy's around(x, 4): rint(x * 1e4) / 1e4 with round-half-to-even.
double round4(double x);

/// Per-sample threshold test before the window passes.
std::vector<std::uint8_t> raw_stance(const ImuSeries& imu, const StanceDetectorSettings& s);

/// The two in-place window passes of algorithms.md s.3 (a later k sees what an earlier k wrote).
void window_filter(std::vector<std::uint8_t>& stance, int window);

/// raw_stance followed by window_filter: 1 = foot at rest.
std::vector<std::uint8_t> detect_stance(const ImuSeries& imu, const StanceDetectorSettings& s);

}  // namespace pdr::engine
