// Shapiro-Wilk W and its p-value by Royston (1995), Algorithm AS R94, Appl. Statist. 44(4),
// 547-551, following R's src/library/stats/src/swilk.c (uncensored case, double precision) and
// R's shapiro.test() wrapper; Boost's normal quantile/cdf stand in for R's qnorm/pnorm.
#include "stats/shapiro_wilk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "stats/descriptive.hpp"

namespace pdr::stats {

namespace {

// AS R94 polynomial coefficients, as in swilk.c.
constexpr std::array<double, 2> kG{-2.273, 0.459};                                              // gamma(n), n <= 11
constexpr std::array<double, 6> kC1{0.0, 0.221157, -0.147981, -2.07119, 4.434685, -2.706056};   // a_n
constexpr std::array<double, 6> kC2{0.0, 0.042981, -0.293762, -1.752461, 5.682633, -3.582633};  // a_{n-1}
constexpr std::array<double, 4> kC3{0.544, -0.39978, 0.025054, -6.714e-4};                      // mean, n <= 11
constexpr std::array<double, 4> kC4{1.3822, -0.77857, 0.062767, -0.0020322};                    // log sd, n <= 11
constexpr std::array<double, 4> kC5{-1.5861, -0.31082, -0.083751, 0.0038915};                   // mean, n >= 12
constexpr std::array<double, 3> kC6{-0.4803, -0.082676, 0.0030302};                             // log sd, n >= 12

constexpr std::size_t kMinN = 3, kMaxN = 5000;

/// AS 181.2 poly(): c[0] + x (c[1] + x (c[2] + ...)), evaluated in swilk.c's order so the
/// rounding matches R's.
template <std::size_t N>
double poly(const std::array<double, N>& c, double x) {
  double result = c[0];
  if constexpr (N > 1) {
    double p = x * c[N - 1];
    for (std::size_t j = N - 2; j > 0; --j) p = (p + c[j]) * x;
    result += p;
  }
  return result;
}

/// The n/2 positive coefficients a[1..n/2] (a[0] unused, 1-based as in swilk.c): the weight of
/// the i-th largest value is +a[i], of the i-th smallest -a[i].
std::vector<double> coefficients(std::size_t n) {
  const std::size_t half = n / 2;
  std::vector<double> a(half + 1, 0.0);
  if (n == 3) {
    a[1] = std::sqrt(0.5);
    return a;
  }
  const boost::math::normal standard;
  const double an = static_cast<double>(n);
  const double an25 = an + 0.25;
  double summ2 = 0.0;
  for (std::size_t i = 1; i <= half; ++i) {  // Blom scores m_i, negative
    a[i] = boost::math::quantile(standard, (static_cast<double>(i) - 0.375) / an25);
    summ2 += a[i] * a[i];
  }
  summ2 *= 2.0;
  const double ssumm2 = std::sqrt(summ2);
  const double rsn = 1.0 / std::sqrt(an);
  const double a1 = poly(kC1, rsn) - a[1] / ssumm2;
  std::size_t first_scaled = 2;
  double fac = 0.0;
  if (n > 5) {  // the two extreme coefficients come from Royston's polynomials
    first_scaled = 3;
    const double a2 = -a[2] / ssumm2 + poly(kC2, rsn);
    fac = std::sqrt((summ2 - 2.0 * (a[1] * a[1]) - 2.0 * (a[2] * a[2])) / (1.0 - 2.0 * (a1 * a1) - 2.0 * (a2 * a2)));
    a[2] = a2;
  } else {
    fac = std::sqrt((summ2 - 2.0 * (a[1] * a[1])) / (1.0 - 2.0 * (a1 * a1)));
  }
  a[1] = a1;
  for (std::size_t i = first_scaled; i <= half; ++i) a[i] /= -fac;
  return a;
}

/// Weight of the sorted value with 0-based index i (swilk.c: sign(i - j) * a[1 + min(i, j)]).
double weight(const std::vector<double>& a, std::size_t n, std::size_t i) {
  const std::size_t j = n - 1 - i;
  if (i == j) return 0.0;
  return i < j ? -a[1 + i] : a[1 + j];
}

/// 1 - W for sorted x, computed as swilk.c does to avoid rounding for W near 1.
double one_minus_w(const std::vector<double>& x, const std::vector<double>& a) {
  const std::size_t n = x.size();
  const double range = x[n - 1] - x[0];
  double sa = 0.0, sx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sa += weight(a, n, i);
    sx += x[i] / range;
  }
  const double an = static_cast<double>(n);
  sa /= an;
  sx /= an;
  double ssa = 0.0, ssx = 0.0, sax = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double asa = weight(a, n, i) - sa;
    const double xsx = x[i] / range - sx;
    ssa += asa * asa;
    ssx += xsx * xsx;
    sax += asa * xsx;
  }
  const double ssassx = std::sqrt(ssa * ssx);
  return (ssassx - sax) * (ssassx + sax) / (ssa * ssx);
}

/// Royston's p-value of W (w1 = 1 - W).
double p_value(std::size_t n, double w, double w1) {
  if (n == 3) {  // exact: 6/pi (asin(sqrt(W)) - asin(sqrt(3/4))), constants as in swilk.c
    constexpr double pi6 = 1.90985931710274, stqr = 1.04719755119660;
    return std::max(0.0, pi6 * (std::asin(std::sqrt(w)) - stqr));
  }
  const double an = static_cast<double>(n);
  double y = std::log(w1);
  double m = 0.0, s = 0.0;
  if (n <= 11) {  // small samples: normalise -log(gamma - log(1 - W))
    const double gamma = poly(kG, an);
    if (y >= gamma) return 1e-99;  // swilk.c's "obvious" value beyond the approximation's range
    y = -std::log(gamma - y);
    m = poly(kC3, an);
    s = std::exp(poly(kC4, an));
  } else {  // n >= 12: log(1 - W) is normal with mean and sd polynomial in log n
    const double log_n = std::log(an);
    m = poly(kC5, log_n);
    s = std::exp(poly(kC6, log_n));
  }
  // Upper tail through the complement, exact for tiny p.
  return boost::math::cdf(boost::math::complement(boost::math::normal(m, s), y));
}

}  // namespace

ShapiroWilkResult shapiro_wilk(std::span<const double> x) {
  const std::size_t n = x.size();
  if (n < kMinN || n > kMaxN)
    throw std::invalid_argument("Shapiro-Wilk needs a sample size between 3 and 5000, got " + std::to_string(n));
  require_finite(x, "Shapiro-Wilk");
  std::vector<double> sorted(x.begin(), x.end());
  std::sort(sorted.begin(), sorted.end());
  const double range = sorted.back() - sorted.front();
  // R 4.2's shapiro.test(): error only for a zero range; rescale tiny ranges so that swilk.c's
  // own range check (1e-19) cannot fail.
  if (range == 0.0) throw std::invalid_argument("Shapiro-Wilk: all values are identical");
  if (range < 1e-10)
    for (double& v : sorted) v /= range;
  const double w1 = one_minus_w(sorted, coefficients(n));
  ShapiroWilkResult r;
  r.n = n;
  r.W = 1.0 - w1;
  r.p = p_value(n, r.W, w1);
  return r;
}

}  // namespace pdr::stats
