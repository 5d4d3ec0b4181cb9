#pragma once
// Mann-Whitney U (Wilcoxon rank-sum) with the normal approximation, tie and continuity
// correction, as R's wilcox.test(a, b, exact = FALSE, correct = TRUE); the Wilcoxon signed-rank
// test of paired samples as R's wilcox.test(a, b, paired = TRUE).
#include <cstddef>
#include <span>

namespace pdr::stats {

struct MannWhitneyResult {
  std::size_t n_a = 0, n_b = 0;
  double U = 0.0;  ///< for the first sample (R's W)
  double p = 0.0;  ///< two-sided
};

MannWhitneyResult mann_whitney_u(std::span<const double> a, std::span<const double> b);

struct SignedRankResult {
  std::size_t n = 0;      ///< pairs with a non-zero difference (R drops zeros)
  std::size_t zeros = 0;  ///< pairs with a - b == 0, dropped
  double V = 0.0;         ///< sum of the ranks of |a - b| where a - b > 0 (R's V)
  double p = 0.0;         ///< two-sided
  bool exact = false;     ///< exact distribution (n < 50, no ties, no zeros), else normal approximation
};

/// R's wilcox.test(a, b, paired = TRUE) with its defaults (exact = NULL, correct = TRUE,
/// two-sided): differences a - b, zeros dropped; the exact null distribution when fewer than 50
/// pairs remain and there are neither ties nor zeros, else the normal approximation with tie
/// and continuity correction. Throws when the lengths differ or every difference is zero.
SignedRankResult wilcoxon_signed_rank(std::span<const double> a, std::span<const double> b);

}  // namespace pdr::stats
