#include "datasets/sim/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr::datasets::sim {

namespace {
using engine::Vec3;

/// Per-stride jitter of the first n strides, their sum kept.
void jitter(std::vector<double>& strides, std::size_t n, double sd, Rng& rng) {
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    before += strides[i];
    after += (strides[i] *= std::max(0.5, rng.normal(1.0, sd)));
  }
  for (std::size_t i = 0; i < n; ++i) strides[i] *= before / after;
}

/// Strides along one side, from its first footprint to the corner cut `D` metres on: n strides of
/// about `target` (jittered, their sum kept), then, where what is left exceeds the largest cut,
/// one approach stride, so that the footprint before the corner lands in the cut range (where
/// neither fits, the n strides stretch or shrink by a few percent).
std::vector<double> side_run(double D, double target, const GaitSettings& g, Rng& rng) {
  const int n = std::max(0, static_cast<int>(std::floor((D - g.corner_cut_min) / target)));
  double rest = D - n * target;  // in [cut_min, cut_min + target)
  std::vector<double> strides;
  double stretch = 0.0;  // added to each of the n strides where what is left fits neither way
  bool approach = false;
  if (rest > g.corner_cut_max) {
    const double shortest = g.approach_stride_min + g.corner_cut_min;
    if (rest >= shortest || (n > 0 && rest - g.corner_cut_max > shortest - rest)) {
      if (rest < shortest) stretch = -(shortest - rest) / std::max(1, n), rest = shortest;
      const double cut_mid = 0.5 * (g.corner_cut_min + g.corner_cut_max);
      const double len = std::clamp(rest - cut_mid, g.approach_stride_min, g.approach_stride_max);
      strides.assign(static_cast<std::size_t>(n), target + stretch);
      strides.push_back(len);
      approach = true;
    } else if (n > 0) {
      stretch = (rest - g.corner_cut_max) / n;
    }
  }
  if (!approach) strides.assign(static_cast<std::size_t>(n), target + stretch);
  jitter(strides, static_cast<std::size_t>(n), g.stride_length_jitter, rng);
  return strides;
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

  // Footprints on the course rectangle, clockwise (z up: negative yaw). Corners 1-3 are cut by
  // one diagonal stride that carries most of the heading change; the walk ends where it began.
  struct Footprint {
    Vec3 pos;
    double yaw;
  };
  std::vector<Footprint> prints{{Vec3::Zero(), rng.normal(0.0, g.toe_jitter_sd) * engine::kRadPerDeg}};
  const bool short_first = rng.uniform() < g.short_first_probability,
             short_last = rng.uniform() < g.short_last_probability;
  Vec3 corner = Vec3::Zero();
  double along = 0.0;  // distance of the current footprint from this side's first corner
  auto step_to = [&](const Vec3& pos, double yaw) {
    prints.push_back({pos, yaw + rng.normal(0.0, g.toe_jitter_sd) * engine::kRadPerDeg});
  };
  for (int j = 0; j < 4; ++j) {
    const double heading = -90.0 * engine::kRadPerDeg * j;
    const Vec3 dir(std::cos(heading), std::sin(heading), 0.0);
    const double side = sides[static_cast<std::size_t>(j)];
    if (j == 0 && short_first) step_to(dir * (along = rng.uniform(g.first_short_min, g.first_short_max)), heading);
    if (j < 3) {
      for (double len : side_run(side - along, target, g, rng)) step_to(corner + dir * (along += len), heading);
      // The diagonal stride: onto the next side, turned by most of the corner's 90 deg.
      const double next_heading = heading - 90.0 * engine::kRadPerDeg;
      const Vec3 next_dir(std::cos(next_heading), std::sin(next_heading), 0.0);
      along = rng.uniform(g.corner_cut_min, g.corner_cut_max);
      corner += dir * side;
      const double share = rng.uniform(g.turn_share_min, g.turn_share_max);
      step_to(corner + next_dir * along,
              heading - share * (90.0 + rng.normal(0.0, g.turn_angle_sd)) * engine::kRadPerDeg);
    } else {  // back to the start: strides of about the walker's length, the last one short
      const double last = short_last ? rng.uniform(g.last_short_min, g.last_short_max) : 0.0;
      const double rest = side - along - last;
      // Without a short last stride the walker still takes two (real: 19 strides either way).
      std::vector<double> mid(static_cast<std::size_t>(std::max(last > 0.0 ? 1L : 2L, std::lround(rest / target))),
                              0.0);
      for (auto& len : mid) len = rest / static_cast<double>(mid.size());
      if (last > 0.0) mid.push_back(last);
      for (double len : mid) step_to(corner + dir * (along += len), heading);
    }
  }
  prints.back().pos = Vec3::Zero();  // closes exactly (the corner sum is rounded)
  prints.back().yaw += rng.normal(g.end_yaw_mean, g.end_yaw_sd) * engine::kRadPerDeg;

  // Stride times: nearly constant, a bit shorter for short strides, scaled to the speed.
  const std::size_t n = prints.size() - 1;
  std::vector<double> weight(n);
  double weight_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double len = (prints[k + 1].pos - prints[k].pos).norm();
    weight[k] = (g.short_stride_time + (1.0 - g.short_stride_time) * std::min(1.2, len / target)) *
                std::max(0.7, rng.normal(1.0, g.stride_time_jitter));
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
    s.shape.swing_pace = g.swing_pace;
    s.shape.impact = g.impact * size * jit();
    s.shape.impact_roll = g.impact_roll * engine::kRadPerDeg * size * jit();
    s.shape.toe_snap = g.toe_snap * size * jit();
    s.shape.impact_hz = g.impact_hz;
    s.shape.impact_sigma = g.impact_sigma;
    // Corners: the heading change spreads over heel-off and swing (real turn strides: 170-290 deg/s).
    const bool turning = std::abs(s.yaw_to - s.yaw_from) > 20.0 * engine::kRadPerDeg;
    s.shape.turn_start = turning ? 0.43 : 0.50;
    s.shape.turn_end = turning ? 0.95 : 0.90;
    s.t_start = t;
    s.duration = T;
    t += T;
    path.strides.push_back(s);
  }
  path.duration = t + rng.uniform(g.stand_end_min, g.stand_end_max);
  return path;
}

}  // namespace pdr::datasets::sim
