#pragma once
// Shapiro-Wilk normality test by Royston's algorithm AS R94 (as R's shapiro.test and SciPy).
#include <cstddef>
#include <span>

namespace pdr::stats {

struct ShapiroWilkResult {
  std::size_t n = 0;
  double W = 0.0;
  double p = 0.0;
};

/// Defined for 3 <= n <= 5000; throws std::invalid_argument outside that range, for
/// non-finite values, and when all values are equal (R: "all 'x' values are identical").
ShapiroWilkResult shapiro_wilk(std::span<const double> x);

}  // namespace pdr::stats
