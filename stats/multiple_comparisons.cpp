#include "stats/multiple_comparisons.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "stats/descriptive.hpp"

namespace pdr::stats {

std::vector<double> holm_adjust(std::span<const double> p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(p[i] >= 0.0 && p[i] <= 1.0))
      throw std::invalid_argument("Holm adjustment: p-value " + std::to_string(i + 1) + " is not in [0, 1]");
  // R p.adjust "holm": pmin(1, cummax((n - i + 1) * p[o]))[ro], o = order(p) (stable).
  const std::size_t n = p.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return p[i] < p[j]; });
  std::vector<double> adjusted(n);
  double running_max = 0.0;
  for (std::size_t rank = 0; rank < n; ++rank) {
    running_max = std::max(running_max, static_cast<double>(n - rank) * p[order[rank]]);
    adjusted[order[rank]] = std::min(1.0, running_max);
  }
  return adjusted;
}

double hedges_g(std::span<const double> a, std::span<const double> b) {
  if (a.size() < 2 || b.size() < 2) throw std::invalid_argument("Hedges' g needs at least 2 values in each sample");
  require_finite(a, "Hedges' g, first sample");
  require_finite(b, "Hedges' g, second sample");
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  // Hedges (1981): d with the pooled sd, times J = 1 - 3 / (4 (na + nb) - 9).
  const double pooled_var = ((na - 1.0) * variance(a) + (nb - 1.0) * variance(b)) / (na + nb - 2.0);
  if (!(pooled_var > 0.0)) throw std::invalid_argument("Hedges' g: both samples are constant (pooled sd is zero)");
  const double d = (mean(a) - mean(b)) / std::sqrt(pooled_var);
  return d * (1.0 - 3.0 / (4.0 * (na + nb) - 9.0));
}

}  // namespace pdr::stats
