#include "experiments/sweep_run.hpp"

#include <chrono>
#include <optional>

#include "experiments/interrupt.hpp"
#include "experiments/sweep_statistics.hpp"
#include "reports/outputs.hpp"

namespace pdr::experiments {

reports::SweepResults run_and_write(const SweepConfig& c, const RunOptions& o, const SweepOutput& out) {
  auto results = run_sweep(c, o);
  std::optional<DeferInterrupts> hold;
  if (o.shard.active()) {  // walks and provenance only: the statistics are merge's, over all shards
    if (out.hold_interrupts) hold.emplace();
    if (!out.dir.empty()) reports::write_shard_outputs(out.dir, results);
    return results;
  }
  const auto t0 = std::chrono::steady_clock::now();
  compute_statistics(results);
  results.provenance.seconds_stats = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.hold_interrupts) hold.emplace();  // from here the files are written
  if (!out.dir.empty()) reports::write_outputs(out.dir, results, {c.outputs.figures});
  return results;
}

}  // namespace pdr::experiments
