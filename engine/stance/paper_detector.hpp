#pragma once
// Zero-velocity (stance) detector, paper eqs. (27)-(28), reference semantics (docs/methods/iez-filters.md s3).
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/parameter_info.hpp"
#include "engine/types.hpp"

namespace pdr::engine {

struct StanceDetectorSettings {
  double gyro_threshold = 0.6;  ///< |w| below this [rad/s] (raw rate, not bias-corrected)
  double accel_low = 9.0;       ///< |f| above this [m/s^2]
  double accel_high = 11.0;     ///< |f| below this [m/s^2]
  int window = 10;              ///< W of the two in-place window passes [samples]
};
inline constexpr StanceDetectorSettings kDefaultStanceDetector{};

/// The detector's tunable fields, for an algorithm's visit_parameters (engine/algorithm.hpp).
template <class F>
void visit_parameters(StanceDetectorSettings& s, F&& f) {
  f(ParameterInfo{"stance.gyro_threshold", "rad/s", 1.0, "stance if |w| is below"}, s.gyro_threshold);
  f(ParameterInfo{"stance.accel_low", "m/s^2", 1.0, "stance if |f| is above"}, s.accel_low);
  f(ParameterInfo{"stance.accel_high", "m/s^2", 1.0, "stance if |f| is below"}, s.accel_high);
  f(ParameterInfo{"stance.window", "samples", 1.0, "window W of the two in-place passes"}, s.window);
}

/// numpy's around(x, 4): rint(x * 1e4) / 1e4 with round-half-to-even. Inline, so that raw_stance
/// inlines it (docs/results/speed.md, "Inlining in the IEZ step").
inline double round4(double x) { return std::nearbyint(x * 1e4) / 1e4; }

/// Per-sample threshold test before the window passes.
std::vector<std::uint8_t> raw_stance(const ImuSeries& imu, const StanceDetectorSettings& s);

/// The two in-place window passes of docs/methods/iez-filters.md s3 (a later k sees what an earlier k wrote).
void window_filter(std::vector<std::uint8_t>& stance, int window);

/// raw_stance followed by window_filter: 1 = foot at rest.
std::vector<std::uint8_t> detect_stance(const ImuSeries& imu, const StanceDetectorSettings& s);

}  // namespace pdr::engine
