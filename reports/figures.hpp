#pragma once
// Hand-written SVG figures of a sweep: the trajectories of each configuration with one panel per
// algorithm and all walks overlaid (the paper's Figs. 4-7), and box plots of EP and |ED| by
// algorithm, by configuration and by both (Figs. 8-13).
#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace pdr::reports {

struct Figure {
  std::string file;     ///< e.g. "trajectories_C03.svg"
  std::string caption;
  std::string svg;
};

std::vector<Figure> make_figures(const SweepResults& r);

}  // namespace pdr::reports
