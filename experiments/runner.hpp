#pragma once
// The sweep: jobs = algorithm x recording, recording-major (job = recording * n_algorithms +
// algorithm), run on all cores; each job writes its own slot, so results do not depend on the
// thread count. A shard K/N runs the contiguous block [floor((K-1) T / N), floor(K T / N)) of the
// T jobs, so shards only materialise the recordings they need.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/recording.hpp"
#include "experiments/config.hpp"
#include "experiments/dataset_sources.hpp"
#include "reports/sweep.hpp"

namespace pdr::experiments {

/// Deterministic: datasets in config order, then configurations in config order, then walks or
/// files (sorted by name), then IMUs.
std::vector<RecordingRef> list_recordings(const SweepConfig& c);
Materialized materialize(const SweepConfig& c, const RecordingRef& ref);

struct Shard {
  std::size_t index = 0;  ///< 0-based
  std::size_t count = 1;
  bool active() const { return count > 1 || index > 0; }
  std::string text() const { return std::to_string(index + 1) + "/" + std::to_string(count); }
};
/// "K/N" with 1 <= K <= N; throws std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);
std::pair<std::size_t, std::size_t> shard_range(std::size_t total_jobs, const Shard& s);

struct RunOptions {
  std::size_t threads = 0;  ///< 0 = all cores
  Shard shard;
  bool progress = false;  ///< done/total, rate, ETA on stderr
  std::string command_line;
};

/// Runs the jobs of the shard and returns their walk records (with downsampled trajectories)
/// and provenance; statistics are left to compute_statistics (experiments/sweep_statistics.hpp).
reports::SweepResults run_sweep(const SweepConfig& c, const RunOptions& o);

/// The parts of SweepResults that come from the config alone (algorithms, configurations,
/// statistics options, provenance of the config).
reports::SweepResults results_skeleton(const SweepConfig& c);

}  // namespace pdr::experiments
