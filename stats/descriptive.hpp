#pragma once
// Descriptive statistics of one sample.
#include <cstddef>
#include <span>

namespace pdr::stats {

struct Descriptive {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< sample standard deviation (n - 1); 0 when n < 2
  double median = 0.0;
  double q1 = 0.0;  ///< quartiles by R's default (type 7) rule
  double q3 = 0.0;
  double iqr = 0.0;
  double min = 0.0;
  double max = 0.0;
};

/// Throws std::invalid_argument when x is empty or holds a non-finite value.
Descriptive describe(std::span<const double> x);

/// Arithmetic mean as R's mean(): long-double sum and one refinement pass. Empty -> NaN.
double mean(std::span<const double> x);

/// Sample variance (n - 1) as R's var(): two-pass about the refined mean. n < 2 -> NaN.
double variance(std::span<const double> x);

/// Throws std::invalid_argument naming `what` when x holds a NaN or infinite value.
void require_finite(std::span<const double> x, const char* what);

/// Quantile by R's type 7 rule of sorted data, p in [0, 1].
double quantile_sorted(std::span<const double> sorted, double p);

}  // namespace pdr::stats
