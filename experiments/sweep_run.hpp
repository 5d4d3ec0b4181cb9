#pragma once
// A sweep from config to outputs, as `pdrbench run` and the Python module's sweep() both do it:
// the jobs (runner.hpp), then for a whole sweep its statistics and every output file, for a shard
// its walks only (merge computes the statistics over all shards).
#include <string>

#include "experiments/config.hpp"
#include "experiments/runner.hpp"
#include "reports/sweep.hpp"

namespace pdr::experiments {

struct SweepOutput {
  std::string dir;               ///< where the outputs go; empty: none written
  bool hold_interrupts = false;  ///< Ctrl-C waits until every file is complete (the CLI; interrupt.hpp)
};

/// Runs `c` under `o` and writes its outputs into `out.dir`, which the caller has checked before
/// any work (reports::ensure_writable_dir); the statistics' time goes into the provenance.
reports::SweepResults run_and_write(const SweepConfig& c, const RunOptions& o, const SweepOutput& out);

}  // namespace pdr::experiments
