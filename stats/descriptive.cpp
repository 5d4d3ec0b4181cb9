#include "stats/descriptive.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdr::stats {

double mean(std::span<const double> x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  // R summary.c (real_mean): long-double sum, then add the mean residual to undo rounding.
  const auto n = static_cast<long double>(x.size());
  long double s = 0.0L;
  for (double v : x) s += v;
  s /= n;
  if (std::isfinite(static_cast<double>(s))) {
    long double t = 0.0L;
    for (double v : x) t += static_cast<long double>(v) - s;
    s += t / n;
  }
  return static_cast<double>(s);
}

double variance(std::span<const double> x) {
  if (x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  // R cov.c: sum of squared deviations about the mean, accumulated in long double.
  const long double m = mean(x);
  long double ss = 0.0L;
  for (double v : x) {
    const long double d = static_cast<long double>(v) - m;
    ss += d * d;
  }
  return static_cast<double>(ss / static_cast<long double>(x.size() - 1));
}

void require_finite(std::span<const double> x, const char* what) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(std::string(what) + ": value " + std::to_string(i + 1) + " is not finite (" +
                                  std::to_string(x[i]) + ")");
}

double quantile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) throw std::invalid_argument("quantile of an empty sample");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile probability must be in [0, 1]");
  // R quantile.default type 7: index = (n - 1) p (0-based), (1 - h) x[lo] + h x[hi].
  const double index = static_cast<double>(sorted.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(index));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double h = index - static_cast<double>(lo);
  if (h == 0.0 || sorted[hi] == sorted[lo]) return sorted[lo];
  return (1.0 - h) * sorted[lo] + h * sorted[hi];
}

Descriptive describe(std::span<const double> x) {
  if (x.empty()) throw std::invalid_argument("descriptive statistics of an empty sample");
  require_finite(x, "descriptive statistics");
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  Descriptive d;
  d.n = x.size();
  d.mean = mean(x);
  d.sd = x.size() < 2 ? 0.0 : std::sqrt(variance(x));
  const std::size_t half = sorted.size() / 2;  // R median(): middle value or mean of the two
  d.median = sorted.size() % 2 == 1 ? sorted[half] : mean(std::span<const double>(sorted).subspan(half - 1, 2));
  d.q1 = quantile_sorted(sorted, 0.25);
  d.q3 = quantile_sorted(sorted, 0.75);
  d.iqr = d.q3 - d.q1;
  d.min = sorted.front();
  d.max = sorted.back();
  return d;
}

}  // namespace pdr::stats
