#pragma once
// Statistics of a sweep from its walk records (docs/methods/iez-filters.md s9): per cell and metric,
// one pass of outlier removal, descriptive statistics and Shapiro-Wilk on what remains; Welch's
// test for every pair of cells and for the named comparisons (Holm-adjusted within each metric).
// Run on a whole sweep, or on the union of merged shards.
#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace pdr::experiments {

/// Fills cells, all_pairs and comparisons from walks, algorithms, configurations and statistics.
void compute_statistics(reports::SweepResults& r);

/// Merges shard results of the same sweep (same config hash and job count) into one, walks in
/// job order; throws std::invalid_argument when they do not belong together, overlap, or leave
/// jobs missing. Parts that name their shard (provenance.shard "K/N") must be the N shards, each
/// once and holding its own slice; the error names each missing one ("shard 2/4: no
/// results.json"). `names[i]` (e.g. the folder) names part i in errors. Statistics are not computed.
reports::SweepResults merge_results(std::vector<reports::SweepResults> parts,
                                    const std::vector<std::string>& names = {});

}  // namespace pdr::experiments
