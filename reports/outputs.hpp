#pragma once
// Writes every output of a sweep into one folder, each file atomically: results.json,
// tables.md, walks.csv, figures/*.svg, index.html (tables and figures together, opens from
// disk) and, for a shard, trajectories.json (the downsampled paths merge needs for figures).
#include <string>

#include <vector>

#include "reports/figures.hpp"
#include "reports/sweep.hpp"

namespace pdr::reports {

struct OutputOptions {
  bool figures = true;
  bool trajectories = false;  ///< write trajectories.json (shards)
};

void write_outputs(const std::string& dir, const SweepResults& r, const OutputOptions& o);

/// `figures` empty: tables only.
std::string index_html(const SweepResults& r, const std::vector<Figure>& figures);

}  // namespace pdr::reports
