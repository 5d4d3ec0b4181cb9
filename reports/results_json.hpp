#pragma once
// results.json: the machine-readable record of a sweep (schema in docs/usage/reports.md, version
// kSchemaVersion). Walks, options and provenance are read back by merge and check, which
// recompute the statistics from the walks.
#include <string>

#include "reports/sweep.hpp"

namespace pdr::reports {

std::string results_to_json(const SweepResults& r);

/// Reads what results_to_json wrote (walks without trajectories, algorithms, configurations,
/// statistics options, provenance); cells and tests are left empty. Throws
/// datasets-free std::invalid_argument naming `name` on a malformed file or another schema.
SweepResults results_from_json(const std::string& text, const std::string& name);

/// Downsampled trajectories of a shard, keyed by job, so that merge can draw the figures.
std::string trajectories_to_json(const SweepResults& r);
/// Fills WalkRecord::trajectory of `r` from such a file (matching by job).
void trajectories_from_json(const std::string& text, const std::string& name, SweepResults& r);

}  // namespace pdr::reports
