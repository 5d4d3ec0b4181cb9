#include "stats/multiple_comparisons.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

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

}  // namespace pdr::stats
