#pragma once
// One run scored against its recording: the one evaluation path `walk`, the sweep and the Python
// module share (docs/metrics.md). Each presents the figures its own way (JSON, walks.csv, a dict);
// none computes one of its own.
#include <optional>

#include "datasets/recording.hpp"
#include "engine/algorithm.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "engine/metrics/pyshoe_metrics.hpp"
#include "engine/metrics/trajectory_metrics.hpp"
#include "experiments/truth_report.hpp"

namespace pdr::experiments {

struct Score {
  engine::WalkMetrics walk;      ///< eqs. (30)-(31) with the recording's length, distance, displacement
  double stance_fraction = 0.0;  ///< samples the detector found at rest / samples
  TruthFigures truth;            ///< the figures of the recording's kind of truth (truth_report.hpp)
  /// PyShoe's alignment and ARMSE against a per-sample trajectory truth (docs/methods/pyshoe.md
  /// s6-s7); NaN figures where that alignment is undefined (an estimate still at its start).
  std::optional<engine::PyshoeScore> pyshoe;
};

/// Scores a successful run (`run.ok()`). `footsteps` sets the stance-phase rules and alignment
/// stride of footstep truth; `paths`, when given, receives what a figure draws.
Score score(const datasets::Recording& rec, const engine::RunResult& run,
            const engine::FootstepSettings& footsteps = engine::kDefaultFootstep, TruthPaths* paths = nullptr);

}  // namespace pdr::experiments
