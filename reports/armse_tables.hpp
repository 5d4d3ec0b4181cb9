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

/// The grid value of the run a grid entry makes at its own setting, without the grid key (the
/// setting fixed before the data: protocol (i) of grid_best_markdown).
inline constexpr const char* kGridDefaultValue = "default";

/// Markdown: one row per algorithm label, in the order the sweep lists them.
std::string armse_table_markdown(const SweepResults& r);

/// Markdown: per recording and grid entry, the grid value with the smallest unrounded value of
/// the entry's best_by metric (SweepResults::grid_best_by, else kDefaultGridMetric); exact
/// ties go to the later grid value, as in PyShoe's own search (docs/methods/pyshoe.md s5 end), which
/// compares 2-D ARMSE rounded to mm instead. Then, per entry, the four protocols of choosing
/// the setting (docs/results/protocols.md "The four protocols"): (i) the entry's default (its
/// kGridDefaultValue run), (ii) the best single value on all recordings, (iii) chosen on the
/// other recordings and scored on the one left out, and chosen on the other datasets and scored
/// on the one left out, (iv) the best value per recording (oracle).
std::string grid_best_markdown(const SweepResults& r);

/// Protocol (ii)-(iii)'s choice: among the values with a figure on every recording of `on`,
/// the one with the smallest sum there (ties: the later value); -1 when none has all.
/// figures[v][k]: value v's figure on recording k (NaN: none).
int choose_grid_value(const std::vector<std::vector<double>>& figures, const std::vector<std::size_t>& on);

}  // namespace pdr::reports
