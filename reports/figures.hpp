#pragma once
// Hand-written SVG figures of a sweep: for every dataset with a truth (reports/tables.hpp
// report_datasets) one walk of each algorithm against its truth and a box plot of the dataset's
// headline figure; for the paper's columns the trajectories of each configuration with one panel
// per algorithm and all walks overlaid (the paper's Figs. 4-7), and box plots of EP and |ED| by
// algorithm, by configuration and by both (Figs. 8-13). A box plot whose values spread over more
// than a decade has a log axis.
#include <cstddef>
#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace pdr::reports {

struct Figure {
  std::string file;  ///< e.g. "trajectories_C03.svg"
  std::string caption;
  std::string svg;
};

std::vector<Figure> make_figures(const SweepResults& r);

/// How many algorithms get a colour of their own; past that the colours repeat.
inline constexpr std::size_t kSeriesColors = 20;
/// The colour of the i-th algorithm (or configuration) in every figure, "#rrggbb".
const char* series_color(std::size_t i);

}  // namespace pdr::reports
