#pragma once
// Mann-Whitney U (Wilcoxon rank-sum) with the normal approximation, tie and continuity
// correction, as R's wilcox.test(a, b, exact = FALSE, correct = TRUE).
#include <cstddef>
#include <span>

namespace pdr::stats {

struct MannWhitneyResult {
  std::size_t n_a = 0, n_b = 0;
  double U = 0.0;  ///< for the first sample (R's W)
  double p = 0.0;  ///< two-sided
};

MannWhitneyResult mann_whitney_u(std::span<const double> a, std::span<const double> b);

}  // namespace pdr::stats
