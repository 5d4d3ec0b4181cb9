#pragma once
// A run scored against its recording's trajectory truth with PyShoe's metric (docs/methods/pyshoe.md s6-s7),
// shared by `walk` and the sweep runner.
#include <optional>
#include <string>

#include "datasets/recording.hpp"
#include "engine/algorithm.hpp"
#include "engine/metrics/pyshoe_metrics.hpp"

namespace pdr::experiments {

/// Alignment and ARMSE against a per-sample trajectory truth; a left-handed truth (PyShoe's
/// VICON frame) is compared with the estimate's y negated. nullopt without such a truth, or
/// when the run is too short for PyShoe's fallback alignment index.
std::optional<engine::PyshoeScore> pyshoe_truth_score(const datasets::Recording& rec, const engine::RunResult& run);

/// PyShoe's alignment (docs/methods/pyshoe.md s6) behind that score, in the same comparison frame (a
/// left-handed truth: the estimate's y negated); nullopt when the score is.
std::optional<engine::PyshoeAlignment> pyshoe_truth_alignment(const datasets::Recording& rec,
                                                              const engine::RunResult& run);

/// The algorithm's stance detector as a short name: "shoe", ..., or "labels:<variable>".
std::string detector_of(const engine::Algorithm& a);

/// The recording's stored figure for that detector (PyShoe's trial_error_<d>), if any.
std::optional<double> stored_figure(const datasets::Recording& rec, const std::string& detector);

}  // namespace pdr::experiments
