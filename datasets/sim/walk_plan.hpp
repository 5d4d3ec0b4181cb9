#pragma once
// Randomised gait of one walk around the closed clockwise rectangle (docs/methods/simulator.md s1:
// strides, speed, stride time and length, turns, standing times, per-stride shape).
#include <string>

#include "datasets/sim/foot_motion.hpp"
#include "datasets/sim/prng.hpp"
#include "engine/ins/mpu6050.hpp"

namespace pdr::datasets::sim {

/// Walking-speed regime: `seed` as the real walks, `normal` an extrapolation.
enum class Regime { kSeed, kNormal };
const char* regime_name(Regime r);
/// "seed" / "normal"; throws std::invalid_argument otherwise.
Regime parse_regime(const std::string& name);

struct RegimeSettings {
  double speed_min = 0.82;  ///< walking speed range [m/s]
  double speed_max = 0.96;
  double stride_min = 1.22;  ///< straight stride length range, per walk [m] (real ZUPT
                             ///< lengths 1.18-1.29, unclipped about 1.23: +-2 g shortens them)
  double stride_max = 1.32;
  double amplitude_per_speed = 1.0;  ///< relative growth of rotation amplitudes per m/s above 0.9
};
inline constexpr RegimeSettings kSeedRegime{};
inline constexpr RegimeSettings kNormalRegime{1.2, 1.4, 1.43, 1.59, 1.0};

/// Every gait parameter, with the figure of docs/methods/simulator.md s1 it comes from.
struct GaitSettings {
  double width = 2.15;            ///< short side of the course rectangle [m] (real ZUPT paths 2.07-2.37)
  double first_short_min = 0.55;  ///< a short first stride [m] (real 0.55-0.69)
  double first_short_max = 0.70;
  double last_short_min = 0.42;  ///< a short last stride [m] (real 0.42-0.64)
  double last_short_max = 0.65;
  double short_first_probability = 0.4;  ///< else a full first stride (real: 6 of 14 files short)
  double short_last_probability = 0.8;   ///< (real: 11 of 14 short)
  // Corners: the walker keeps to the 0.4 m lane (paper, section IV) but cuts each corner with one
  // diagonal stride, from a footprint `cut` before the corner to one `cut` after it (real turn
  // strides 0.6-1.0 m, heading between the two sides; real footprint chords sum to 20.1-20.9 m of
  // the 22.1 m course, in 18-19 strides).
  double corner_cut_min = 0.40;  ///< footprint distance from the corner [m]
  double corner_cut_max = 0.70;
  double approach_stride_min = 0.80;  ///< the stride that adjusts to reach the cut [m] (real 0.95-1.25)
  double approach_stride_max = 1.25;
  double stride_length_jitter = 0.03;  ///< per-stride relative sd
  double stride_time_jitter = 0.05;    ///< per-stride relative sd (real within-walk sd 0.04-0.08 s)
  double short_stride_time = 0.80;     ///< stride time of a zero-length stride relative to a full one
  double stand_start_min = 1.9;        ///< still before the first stride [s] (real standing 2.2-4.5;
  double stand_start_max = 3.9;        ///< the detector adds the first stride's slow heel-off)
  double stand_end_min = 0.85;         ///< standing after [s] (real 0.8-1.3)
  double stand_end_max = 1.25;
  double turn_share_min = 0.68;  ///< share of a corner's heading change in its diagonal stride
  double turn_share_max = 0.80;
  double turn_angle_sd = 3.0;   ///< foot heading deviation at a corner [deg]
  double toe_jitter_sd = 1.5;   ///< per-footprint heading jitter [deg]
  double end_yaw_mean = -7.5;   ///< the last footprint turned further clockwise [deg] (real
  double end_yaw_sd = 2.5;      ///< heading change foot-flat to foot-flat: -268 to -293, median -275)
  double pitch_scale = 1.015;   ///< template pitch at 0.9 m/s on a straight stride [1]
  double roll_scale = 0.9;      ///< template roll [1]
  double yaw_scale = 1.1;       ///< template yaw [1]
  double swing_pace = 1.04;     ///< late-swing progression speed relative to the template, whose median
                                ///< over strides smears each stride's peak (real peak foot speed 2.6-3.4 m/s) [1]
  double lift = 0.065;          ///< stance-point lift as the toe leaves [m] (real ZUPT foot rise 7-9 cm unclipped)
  double impact = 26.0;         ///< heel-strike transient [m/s^2] (real per-stride peak abs(a) 3.5 g)
  double toe_snap = 5.0;        ///< toe-off transient [m/s^2] (real +-2 g walks: about one +z
                                ///< sample beyond 2 g per stride as the toe leaves, 1-2 at heel strike)
  double impact_roll = 0.6;     ///< heel-strike roll transient [deg] (real: 100-250 deg/s spikes on x)
  double impact_hz = 22.0;      ///< [Hz] (a higher ring gives 4 g peaks the +-4 g walks never reach)
  double impact_sigma = 0.016;  ///< [s]
  double shape_jitter = 0.06;   ///< per-stride relative sd of the shape amplitudes
  double walk_shape_sd = 0.04;  ///< per-walk relative sd of the shape amplitudes
  double gravity = 9.81;        ///< truth g [m/s^2], the counts->SI conversion's value
};
inline constexpr GaitSettings kDefaultGait{};

/// Draws the walk's gait from the stream `rng`: the course is the rectangle of perimeter `length`,
/// clockwise, starting at the origin heading +x; the footprints lie on it and cut its corners.
FootPath plan_walk(const GaitSettings& gait, const RegimeSettings& regime, double length, Rng& rng);

}  // namespace pdr::datasets::sim
