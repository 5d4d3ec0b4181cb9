#include "datasets/sim/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr::datasets::sim {

namespace {
using engine::Vec3;

/// Stride lengths along one side: fixed special strides at its ends, the rest of the side in
/// n near-equal strides of about `target` (jittered, normalised to fill the side exactly). The
/// stride into the corner takes up to `give` metres of what n strides of `target` would leave
/// over, so the straight strides stay nearer the walker's own length.
std::vector<double> side_strides(double side, double first, double last, double target, double jitter, double give,
                                 Rng& rng) {
  const int n = std::max(1, static_cast<int>(std::lround((side - first - last) / target)));
  if (last > 0.0) last += std::clamp(side - first - last - n * target, -give, give);
  const double rest = side - first - last;
  std::vector<double> w(static_cast<std::size_t>(n));
  double sum = 0.0;
  for (auto& x : w) sum += (x = std::max(0.5, rng.normal(1.0, jitter)));
  std::vector<double> out;
  if (first > 0.0) out.push_back(first);
  for (double x : w) out.push_back(rest * x / sum);
  if (last > 0.0) out.push_back(last);
  return out;
}
}  // namespace

const char* regime_name(Regime r) { return r == Regime::kSeed ? "seed" : "normal"; }

Regime parse_regime(const std::string& name) {
  if (name == "seed") return Regime::kSeed;
  if (name == "normal") return Regime::kNormal;
  throw std::invalid_argument("unknown regime '" + name + "' (seed, normal)");
}

FootPath plan_walk(const GaitSettings& g, const RegimeSettings& r, double length, Rng& rng) {
  if (!(length > 4.0 * g.width)) throw std::invalid_argument("walk length must exceed twice the rectangle's width");
  const double speed = rng.uniform(r.speed_min, r.speed_max);
  const double target = rng.uniform(r.stride_min, r.stride_max);
  const double long_side = length / 2.0 - g.width;
  const std::array<double, 4> sides{long_side, g.width, long_side, g.width};

  // Footprints: the corners are footprints, so the footprint polygon is the rectangle and its
  // perimeter is the true length exactly. Headings turn clockwise (z up: negative yaw).
  struct Footprint { Vec3 pos; double yaw; };
  std::vector<Footprint> prints{{Vec3::Zero(), rng.normal(0.0, g.toe_jitter_sd) * engine::kRadPerDeg}};
  Vec3 corner = Vec3::Zero();
  const bool short_first = rng.uniform() < g.short_first_probability, short_last = rng.uniform() < g.short_last_probability;
  for (int j = 0; j < 4; ++j) {
    const double heading = -90.0 * engine::kRadPerDeg * j;
    const Vec3 dir(std::cos(heading), std::sin(heading), 0.0);
    const double end_stride = rng.uniform(g.end_stride_min, g.end_stride_max);
    const double first = j == 0 && short_first ? end_stride : 0.0;
    const double turn_stride = rng.uniform(g.turn_stride_min, g.turn_stride_max);
    const double last = j < 3 ? turn_stride : short_last ? end_stride : 0.0;
    const auto lengths = side_strides(sides[static_cast<std::size_t>(j)], first, last, target, g.stride_length_jitter,
                                      g.turn_stride_give, rng);
    double along = 0.0;
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      along += lengths[i];
      const bool at_corner = i + 1 == lengths.size();
      double yaw = heading + rng.normal(0.0, g.toe_jitter_sd) * engine::kRadPerDeg;
      if (at_corner && j < 3)  // part of the corner's turn happens in the stride into it
        yaw = heading - rng.uniform(g.turn_share_min, g.turn_share_max) * (90.0 + rng.normal(0.0, g.turn_angle_sd)) * engine::kRadPerDeg;
      prints.push_back({corner + dir * (at_corner ? sides[static_cast<std::size_t>(j)] : along), yaw});
    }
    corner += dir * sides[static_cast<std::size_t>(j)];
  }
  prints.back().pos = Vec3::Zero();  // closes exactly (the corner sum is rounded)
  prints.back().yaw += rng.normal(g.end_yaw_mean, g.end_yaw_sd) * engine::kRadPerDeg;

  // Stride times: nearly constant, a bit shorter for short strides, scaled to the speed.
  const std::size_t n = prints.size() - 1;
  std::vector<double> weight(n);
  double weight_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double len = (prints[k + 1].pos - prints[k].pos).norm();
    weight[k] = (g.short_stride_time + (1.0 - g.short_stride_time) * std::min(1.2, len / target)) * std::max(0.7, rng.normal(1.0, g.stride_time_jitter));
    weight_sum += weight[k];
  }
  const double walking_time = length / speed;
  const double amp = 1.0 + r.amplitude_per_speed * (speed - 0.9);
  const double walk_shape = std::max(0.7, rng.normal(1.0, g.walk_shape_sd));

  FootPath path;
  path.gravity = g.gravity;
  double t = rng.uniform(g.stand_start_min, g.stand_start_max);
  for (std::size_t k = 0; k < n; ++k) {
    const double T = walking_time * weight[k] / weight_sum;
    Stride s;
    s.from = prints[k].pos;
    s.to = prints[k + 1].pos;
    s.yaw_from = prints[k].yaw;
    s.yaw_to = prints[k + 1].yaw;
    const double len = (s.to - s.from).norm();
    const double size = amp * walk_shape * std::clamp(0.55 + 0.45 * len / target, 0.6, 1.1);
    auto jit = [&] { return std::max(0.5, rng.normal(1.0, g.shape_jitter)); };
    s.shape.pitch_scale = g.pitch_scale * size * jit();
    s.shape.roll_scale = g.roll_scale * size * jit();
    s.shape.yaw_scale = g.yaw_scale * size * jit();
    s.shape.lift = g.lift * jit();
    s.shape.impact = g.impact * size * jit();
    s.shape.impact_roll = g.impact_roll * engine::kRadPerDeg * size * jit();
    s.shape.toe_snap = g.toe_snap * size * jit();
    s.shape.impact_hz = g.impact_hz;
    s.shape.impact_sigma = g.impact_sigma;
    // Corners: the heading change spreads over heel-off and swing (real turn strides: 170-290 deg/s).
    const bool turning = std::abs(s.yaw_to - s.yaw_from) > 20.0 * engine::kRadPerDeg;
    s.shape.turn_start = turning ? 0.42 : 0.50;
    s.shape.turn_end = turning ? 0.92 : 0.90;
    s.t_start = t;
    s.duration = T;
    t += T;
    path.strides.push_back(s);
  }
  path.duration = t + rng.uniform(g.stand_end_min, g.stand_end_max);
  return path;
}

}  // namespace pdr::datasets::sim
