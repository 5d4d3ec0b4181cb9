#include "datasets/sim/simulated_dataset.hpp"

#include <cmath>
#include <stdexcept>

#include "datasets/sim/gait_template.hpp"

namespace pdr::datasets::sim {

namespace {
// Stream tags: independent random streams of one walk.
enum Stream : std::uint64_t {
  kGait = 1,
  kBox = 2,
  kImu1 = 3,
  kImu2 = 4,
  kTimestamps = 5,
  kNoise1 = 6,
  kNoise2 = 7,
  kShock = 8
};
}  // namespace

std::string walk_file_name(engine::RangeConfig c, std::uint64_t seed, int index) {
  const std::string code{static_cast<char>('0' + c.accel), static_cast<char>('0' + c.gyro)};
  std::string nn = std::to_string(index);
  if (nn.size() < 2) nn.insert(0, 2 - nn.size(), '0');
  return "conf-" + code + code + "-sim" + std::to_string(seed) + "-" + nn + ".csv";
}

SimulatedWalk simulate_walk(const SimulationRequest& r, int index) {
  if (!(r.length_m > 0.0) || !std::isfinite(r.length_m)) throw std::invalid_argument("walk length must be positive");
  const SimulatorSettings& set = r.settings;
  const std::uint64_t cfg_key =
      set.same_walks_across_configs ? 0u : static_cast<std::uint64_t>(1 + 4 * r.config.accel + r.config.gyro);
  const auto idx = static_cast<std::uint64_t>(index);
  auto stream = [&](Stream tag) { return Rng{r.seed, idx, cfg_key, static_cast<std::uint64_t>(r.regime), tag}; };

  SimulatedWalk w;
  w.name = walk_file_name(r.config, r.seed, index);
  Rng gait_rng = stream(kGait);
  w.path = plan_walk(set.gait, r.regime == Regime::kSeed ? set.seed_regime : set.normal_regime, r.length_m, gait_rng);

  Rng box_rng = stream(kBox), imu1_rng = stream(kImu1), imu2_rng = stream(kImu2);
  const engine::Mat3 box = draw_box(set.sensor, box_rng);
  w.errors[0] = draw_errors(set.sensor, box, 1, imu1_rng);
  w.errors[1] = draw_errors(set.sensor, box, 2, imu2_rng);

  Rng ts_rng = stream(kTimestamps);
  const auto stamps = draw_timestamps(set.sensor, w.path.duration, ts_rng);
  std::vector<double> t_s(stamps.size());
  for (std::size_t k = 0; k < stamps.size(); ++k) t_s[k] = static_cast<double>(stamps[k] - stamps.front()) * 1e-3;

  Rng n1 = stream(kNoise1), n2 = stream(kNoise2);
  Rng shock_rng = stream(kShock);
  const auto shocks = draw_shocks(w.path, set.sensor, shock_rng);               // one box rings for both IMUs
  const MotionSamples motion = sample_motion(w.path, t_s, set.sensor, shocks);  // one box, one motion
  const auto imu1 = sense(motion, t_s, w.errors[0], set.sensor, n1);
  const auto imu2 = sense(motion, t_s, w.errors[1], set.sensor, n2);
  w.rows.resize(stamps.size());
  for (std::size_t k = 0; k < stamps.size(); ++k) {
    auto& row = w.rows[k];
    row.t_ms = stamps[k];
    row.line = 2 * k + 1;
    const auto c1 = to_counts(imu1[k], r.config), c2 = to_counts(imu2[k], r.config);
    std::copy(c1.begin(), c1.end(), row.counts.begin());
    std::copy(c2.begin(), c2.end(), row.counts.begin() + 6);
  }

  WalkTruth& tr = w.truth;
  tr.length_m = r.length_m;
  tr.strides = static_cast<int>(w.path.strides.size());
  const auto& last = w.path.strides.back();
  // Walking starts at the first heel-off proper: before it the foot rolls slower than the
  // detector's 0.6 rad/s, as in every stance.
  const auto& first = w.path.strides.front();
  tr.walking_time_s = last.t_start + last.duration - (first.t_start + kHeelOffPhase * first.duration);
  tr.speed_mps = r.length_m / tr.walking_time_s;
  tr.t_s = t_s;
  tr.n_pos = motion.n_pos;
  for (std::size_t k = 1; k < tr.n_pos.size(); ++k)
    tr.path_length_m += (tr.n_pos[k] - tr.n_pos[k - 1]).head<2>().norm();
  tr.start = tr.n_pos.front();
  tr.end = tr.n_pos.back();
  return w;
}

Recording to_recording(const SimulatedWalk& w, int imu, engine::RangeConfig config) {
  Recording rec = datasets::to_recording(w.rows, imu, config, w.name);
  rec.source = "simulator: " + w.name;
  rec.true_length_m = w.truth.length_m;
  return rec;
}

std::vector<Recording> simulate_recordings(const SimulationRequest& r) {
  std::vector<Recording> out;
  out.reserve(static_cast<std::size_t>(2 * std::max(0, r.walks)));
  for (int i = r.first_index; i < r.first_index + r.walks; ++i) {
    const SimulatedWalk w = simulate_walk(r, i);
    out.push_back(to_recording(w, 1, r.config));
    out.push_back(to_recording(w, 2, r.config));
  }
  return out;
}

}  // namespace pdr::datasets::sim
