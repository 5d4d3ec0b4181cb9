#pragma once
// Welch's unequal-variance t-test and the paired t-test (R's t.test semantics).
#include <cstddef>
#include <span>

namespace pdr::stats {

struct WelchResult {
  std::size_t n_a = 0, n_b = 0;
  double mean_a = 0.0, mean_b = 0.0;
  double t = 0.0;
  double df = 0.0;         ///< Welch-Satterthwaite degrees of freedom
  double p = 0.0;          ///< two-sided
  double p_less = 0.0;     ///< H1: mean_a < mean_b
  double p_greater = 0.0;  ///< H1: mean_a > mean_b
  double ci_low = 0.0;     ///< confidence interval of mean_a - mean_b (two-sided)
  double ci_high = 0.0;
  double conf_level = 0.95;
};

/// Needs n >= 2 in both samples and non-zero total variance; throws std::invalid_argument
/// otherwise (R: "not enough observations" / "data are essentially constant").
WelchResult welch_t_test(std::span<const double> a, std::span<const double> b, double conf_level = 0.95);

struct PairedResult {
  std::size_t n = 0;
  double mean_diff = 0.0;  ///< mean of a - b
  double t = 0.0;
  double df = 0.0;
  double p = 0.0;  ///< two-sided
  double ci_low = 0.0, ci_high = 0.0;
  double conf_level = 0.95;
};

/// a and b of equal length n >= 2, differences not all equal.
PairedResult paired_t_test(std::span<const double> a, std::span<const double> b, double conf_level = 0.95);

}  // namespace pdr::stats
