// Mann-Whitney U by the normal approximation, as R's wilcox.test(x, y, exact = FALSE,
// correct = TRUE) (stats/R/wilcox.test.R): mid-ranks, tie-corrected variance, continuity 0.5.
#include "stats/nonparametric.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/descriptive.hpp"

namespace pdr::stats {

MannWhitneyResult mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  if (a.empty()) throw std::invalid_argument("Mann-Whitney U: the first sample is empty");
  if (b.empty()) throw std::invalid_argument("Mann-Whitney U: the second sample is empty");
  require_finite(a, "Mann-Whitney U, first sample");
  require_finite(b, "Mann-Whitney U, second sample");
  const std::size_t n = a.size() + b.size();
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return pooled[i] < pooled[j]; });

  // Mid-ranks (R's rank(), ties "average"); sum of t^3 - t over tie groups for the variance.
  double rank_sum_a = 0.0, tie_term = 0.0;
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start + 1;
    while (end < n && pooled[order[end]] == pooled[order[start]]) ++end;
    const double mid_rank = (static_cast<double>(start + 1) + static_cast<double>(end)) / 2.0;
    const double t = static_cast<double>(end - start);
    tie_term += t * t * t - t;
    for (std::size_t k = start; k < end; ++k)
      if (order[k] < a.size()) rank_sum_a += mid_rank;
    start = end;
  }
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size()), nn = na + nb;
  MannWhitneyResult r;
  r.n_a = a.size();
  r.n_b = b.size();
  r.U = rank_sum_a - na * (na + 1.0) / 2.0;  // R's W statistic
  const double z0 = r.U - na * nb / 2.0;
  const double sigma = std::sqrt((na * nb / 12.0) * ((nn + 1.0) - tie_term / (nn * (nn - 1.0))));
  if (!(sigma > 0.0)) throw std::invalid_argument("Mann-Whitney U: all values are identical (zero variance of U)");
  const double correction = z0 > 0.0 ? 0.5 : (z0 < 0.0 ? -0.5 : 0.0);  // sign(z) * 0.5
  const double z = (z0 - correction) / sigma;
  const boost::math::normal standard;
  // 2 * min(lower, upper) tail, each computed directly.
  r.p = std::min(1.0, 2.0 * std::min(boost::math::cdf(standard, z), boost::math::cdf(boost::math::complement(standard, z))));
  return r;
}

}  // namespace pdr::stats
