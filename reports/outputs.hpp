#pragma once
// Writes every output of a sweep into one folder, each file atomically: results.json,
// tables.md, walks.csv, figures/*.svg, index.html (tables and figures together, opens from
// disk). A shard writes only what merge needs, no statistics of its partial data.
#include <string>

#include <vector>

#include "reports/figures.hpp"
#include "reports/sweep.hpp"

namespace pdr::reports {

struct OutputOptions {
  bool figures = true;
};

void write_outputs(const std::string& dir, const SweepResults& r, const OutputOptions& o);

/// The outputs of one shard (`r.provenance.shard` set): walks.csv, trajectories.json when
/// `r.figures` (the downsampled paths merge draws the figures from) and results.json, marked partial and without
/// statistics, written last so that its presence means the shard is complete.
void write_shard_outputs(const std::string& dir, const SweepResults& r);

/// `figures` empty: tables only.
std::string index_html(const SweepResults& r, const std::vector<Figure>& figures);

}  // namespace pdr::reports
