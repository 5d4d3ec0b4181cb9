// Mann-Whitney U by the normal approximation, as R's wilcox.test(x, y, exact = FALSE,
// correct = TRUE) (stats/R/wilcox.test.R): mid-ranks, tie-corrected variance, continuity 0.5.
// The signed-rank test as R's wilcox.test(x, y, paired = TRUE) (same file; exact p from the
// distribution of R's psignrank, stats/src/signrank.c).
#include "stats/nonparametric.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/descriptive.hpp"

namespace pdr::stats {

namespace {
/// Mid-ranks of x (R's rank(), ties "average") and the sum of t^3 - t over tie groups.
struct Ranks {
  std::vector<double> rank;
  double tie_term = 0.0;
};

Ranks mid_ranks(std::span<const double> x) {
  const std::size_t n = x.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return x[i] < x[j]; });
  Ranks r;
  r.rank.resize(n);
  for (std::size_t start = 0; start < n;) {
    std::size_t end = start + 1;
    while (end < n && x[order[end]] == x[order[start]]) ++end;
    const double mid_rank = (static_cast<double>(start + 1) + static_cast<double>(end)) / 2.0;
    const double t = static_cast<double>(end - start);
    r.tie_term += t * t * t - t;
    for (std::size_t k = start; k < end; ++k) r.rank[order[k]] = mid_rank;
    start = end;
  }
  return r;
}

/// 2 * min(lower, upper) normal tail of z, each tail computed directly, at most 1.
double two_sided_normal_p(double z) {
  const boost::math::normal standard;
  return std::min(
      1.0, 2.0 * std::min(boost::math::cdf(standard, z), boost::math::cdf(boost::math::complement(standard, z))));
}

/// P(V <= q) of the signed-rank statistic of n pairs (R's psignrank(q, n)): the number of
/// subsets of {1..n} with rank sum k, counted by dynamic programming, over 2^n.
double signrank_cdf(double q, std::size_t n) {
  const std::size_t max_sum = n * (n + 1) / 2;
  if (q < 0.0) return 0.0;
  if (q >= static_cast<double>(max_sum)) return 1.0;
  std::vector<double> count(max_sum + 1, 0.0);
  count[0] = 1.0;
  for (std::size_t r = 1; r <= n; ++r)
    for (std::size_t k = r * (r + 1) / 2; k >= r; --k) count[k] += count[k - r];
  const auto upto = static_cast<std::size_t>(std::floor(q + 1e-7));  // R: q = floor(q + 1e-7)
  double below = 0.0;
  for (std::size_t k = 0; k <= upto; ++k) below += count[k];
  return std::ldexp(below, -static_cast<int>(n));
}
}  // namespace

MannWhitneyResult mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  if (a.empty()) throw std::invalid_argument("Mann-Whitney U: the first sample is empty");
  if (b.empty()) throw std::invalid_argument("Mann-Whitney U: the second sample is empty");
  require_finite(a, "Mann-Whitney U, first sample");
  require_finite(b, "Mann-Whitney U, second sample");
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());

  const Ranks ranks = mid_ranks(pooled);
  const double rank_sum_a =
      std::accumulate(ranks.rank.begin(), ranks.rank.begin() + static_cast<std::ptrdiff_t>(a.size()), 0.0);
  const double tie_term = ranks.tie_term;
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size()), nn = na + nb;
  MannWhitneyResult r;
  r.n_a = a.size();
  r.n_b = b.size();
  r.U = rank_sum_a - na * (na + 1.0) / 2.0;  // R's W statistic
  const double z0 = r.U - na * nb / 2.0;
  const double sigma = std::sqrt((na * nb / 12.0) * ((nn + 1.0) - tie_term / (nn * (nn - 1.0))));
  if (!(sigma > 0.0)) throw std::invalid_argument("Mann-Whitney U: all values are identical (zero variance of U)");
  const double correction = z0 > 0.0 ? 0.5 : (z0 < 0.0 ? -0.5 : 0.0);  // sign(z) * 0.5
  r.p = two_sided_normal_p((z0 - correction) / sigma);
  return r;
}

SignedRankResult wilcoxon_signed_rank(std::span<const double> a, std::span<const double> b) {
  if (a.size() != b.size()) throw std::invalid_argument("Wilcoxon signed-rank: the samples differ in length");
  require_finite(a, "Wilcoxon signed-rank, first sample");
  require_finite(b, "Wilcoxon signed-rank, second sample");
  SignedRankResult r;
  std::vector<double> d, abs_d;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double di = a[i] - b[i];
    if (di == 0.0) {
      ++r.zeros;
      continue;
    }
    d.push_back(di);
    abs_d.push_back(std::abs(di));
  }
  r.n = d.size();
  if (r.n == 0) throw std::invalid_argument("Wilcoxon signed-rank: every difference is zero");
  const Ranks ranks = mid_ranks(abs_d);
  for (std::size_t i = 0; i < r.n; ++i)
    if (d[i] > 0.0) r.V += ranks.rank[i];
  const double n = static_cast<double>(r.n);
  const double centre = n * (n + 1.0) / 4.0;
  r.exact = r.n < 50 && ranks.tie_term == 0.0 && r.zeros == 0;
  if (r.exact) {  // R: 2 P(V' >= V) above the centre, else 2 P(V' <= V); the null is symmetric
    const double max_sum = n * (n + 1.0) / 2.0;
    const double tail = signrank_cdf(r.V > centre ? max_sum - r.V : r.V, r.n);
    r.p = std::min(1.0, 2.0 * tail);
    return r;
  }
  const double z0 = r.V - centre;
  const double sigma = std::sqrt(n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - ranks.tie_term / 48.0);
  const double correction = z0 > 0.0 ? 0.5 : (z0 < 0.0 ? -0.5 : 0.0);  // sign(z) * 0.5
  r.p = two_sided_normal_p((z0 - correction) / sigma);
  return r;
}

}  // namespace pdr::stats
