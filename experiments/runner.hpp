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
#include "reports/sweep.hpp"

namespace pdr::experiments {

/// Where one recording of the sweep comes from; cheap to list, materialised inside its job.
struct RecordingRef {
  std::size_t dataset = 0;  ///< index into SweepConfig::datasets
  DatasetKind kind = DatasetKind::kSimulated;
  engine::RangeConfig config;  ///< the configuration the recording is analysed as
  int imu = 1;
  std::size_t walk_index = 0;  ///< simulated: 0 .. walks-1; files: index into DatasetSpec::files
  std::string path;            ///< real and emulated: the prototype file
  engine::RangeConfig source_config;  ///< emulated: the file's own (wider) configuration
  std::string id;
  std::string column;          ///< the results column: the configuration's code, or the catalog dataset's name
};

/// Deterministic: datasets in config order, then configurations in config order, then walks or
/// files (sorted by name), then IMUs.
std::vector<RecordingRef> list_recordings(const SweepConfig& c);
/// The recording, and for files datasets the format it was read in (its algorithm defaults, an
/// x-io file's 400 Hz timing, apply before the sweep's own parameters).
struct Materialized {
  datasets::Recording recording;
  std::optional<datasets::CsvFormat> format;
};
Materialized materialize(const SweepConfig& c, const RecordingRef& ref);

/// Range emulation (real walks re-quantised to a narrower configuration): counts are
/// re-expressed in the target LSB, rounded, clipped at the int16 limits; a reading saturated in
/// the source stays saturated. Needs target ranges <= source ranges.
datasets::Recording emulate_narrower(const std::string& path, int imu, engine::RangeConfig source,
                                     engine::RangeConfig target);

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
  bool progress = false;    ///< done/total, rate, ETA on stderr
  std::string command_line;
};

/// Runs the jobs of the shard and returns their walk records (with downsampled trajectories)
/// and provenance; statistics are left to compute_statistics (experiments/results.hpp).
reports::SweepResults run_sweep(const SweepConfig& c, const RunOptions& o);

/// The parts of SweepResults that come from the config alone (algorithms, configurations,
/// statistics options, provenance of the config).
reports::SweepResults results_skeleton(const SweepConfig& c);

}  // namespace pdr::experiments
