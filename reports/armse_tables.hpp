#pragma once
// Tables for sweeps over recordings with a trajectory truth scored by PyShoe's ARMSE
// (pyshoe.md s6-s7): per algorithm entry, mean and median ARMSE 2-D and 3-D beside the
// recording's own stored figure; and, for a threshold grid, the best value per recording.
// Empty strings when no walk carries an ARMSE (the paper's sweeps).
#include <string>

#include "reports/sweep.hpp"

namespace pdr::reports {

/// Markdown: one row per algorithm label, in the order the sweep lists them.
std::string armse_table_markdown(const SweepResults& r);

/// Markdown: per recording and grid entry, the grid value with the smallest 2-D ARMSE rounded
/// to mm (ties to the later grid value, as PyShoe's own search, pyshoe.md s5 end).
std::string grid_best_markdown(const SweepResults& r);

}  // namespace pdr::reports
