#pragma once
// Tables for sweeps over recordings with a trajectory truth scored by PyShoe's ARMSE
// (docs/methods/pyshoe.md s6-s7): per algorithm entry, mean and median ARMSE 2-D and 3-D beside the
// recording's own stored figure; and, for a threshold grid, the best value per recording.
// Empty strings when no walk carries an ARMSE (the paper's sweeps).
#include <optional>
#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace pdr::reports {

/// A figure a threshold search may minimise (a grid entry's `best_by`): each ground-truth
/// figure of field_metrics (reports/tables.hpp) in m, named without its "_m" (armse_2d, ...),
/// and EP, abs_ED (eqs. 30-31, ratios).
struct GridMetric {
  std::string name;  ///< as written in the sweep config
  std::string unit;  ///< "m" or "1"
};
inline constexpr const char* kDefaultGridMetric = "armse_2d";
std::vector<GridMetric> grid_metrics();
/// The metric's unrounded value for a walk; nullopt when the walk failed, lacks it or it is
/// not finite.
std::optional<double> grid_metric_value(const WalkRecord& w, const std::string& metric);

/// Markdown: one row per algorithm label, in the order the sweep lists them.
std::string armse_table_markdown(const SweepResults& r);

/// Markdown: per recording and grid entry, the grid value with the smallest unrounded value of
/// the entry's best_by metric (SweepResults::grid_best_by, else kDefaultGridMetric); exact
/// ties go to the later grid value, as in PyShoe's own search (docs/methods/pyshoe.md s5 end), which
/// compares 2-D ARMSE rounded to mm instead.
std::string grid_best_markdown(const SweepResults& r);

}  // namespace pdr::reports
