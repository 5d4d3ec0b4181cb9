// Welch and paired t-tests with R's t.test() semantics (stats/R/t.test.R): same variance
// estimates, Welch-Satterthwaite df, "essentially constant" check and interval construction.
#include "stats/t_tests.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/math/distributions/students_t.hpp>

#include "stats/descriptive.hpp"

namespace pdr::stats {

namespace {

void require_conf_level(double conf_level) {
  if (!(conf_level > 0.0 && conf_level < 1.0))
    throw std::invalid_argument("t-test: conf_level must be in (0, 1), got " + std::to_string(conf_level));
}

/// p-values of a t statistic with df degrees of freedom, and the interval of the estimate
/// t * se at conf_level.
struct TailsAndInterval {
  double p = 0.0, p_less = 0.0, p_greater = 0.0, ci_low = 0.0, ci_high = 0.0;
};

TailsAndInterval tails_and_interval(double t, double df, double se, double conf_level) {
  const boost::math::students_t dist(df);
  TailsAndInterval r;
  // Both tails straight from the cdf and its complement: no 1 - cdf cancellation.
  r.p_less = boost::math::cdf(dist, t);
  r.p_greater = boost::math::cdf(boost::math::complement(dist, t));
  r.p = std::min(1.0, 2.0 * boost::math::cdf(dist, -std::abs(t)));  // R: 2 * pt(-abs(t), df)
  const double q = boost::math::quantile(dist, 1.0 - (1.0 - conf_level) / 2.0);
  r.ci_low = (t - q) * se;  // R: mu + (tstat +- q) * stderr, mu = 0
  r.ci_high = (t + q) * se;
  return r;
}

}  // namespace

WelchResult welch_t_test(std::span<const double> a, std::span<const double> b, double conf_level) {
  require_conf_level(conf_level);
  if (a.size() < 2) throw std::invalid_argument("Welch t-test: not enough observations in the first sample (need 2)");
  if (b.size() < 2) throw std::invalid_argument("Welch t-test: not enough observations in the second sample (need 2)");
  require_finite(a, "Welch t-test, first sample");
  require_finite(b, "Welch t-test, second sample");
  WelchResult r;
  r.n_a = a.size();
  r.n_b = b.size();
  r.mean_a = mean(a);
  r.mean_b = mean(b);
  const double na = static_cast<double>(r.n_a), nb = static_cast<double>(r.n_b);
  const double se2_a = variance(a) / na, se2_b = variance(b) / nb;  // squared standard errors
  const double se = std::sqrt(se2_a + se2_b);
  // R: stderr < 10 eps max(|mean|) is an error; only both samples constant reach it.
  if (se == 0.0 ||
      se < 10.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(r.mean_a), std::abs(r.mean_b)))
    throw std::invalid_argument("Welch t-test: data are essentially constant (both samples have zero variance)");
  // Welch-Satterthwaite: se^4 / (se_a^4 / (na - 1) + se_b^4 / (nb - 1)).
  r.df = (se * se) * (se * se) / (se2_a * se2_a / (na - 1.0) + se2_b * se2_b / (nb - 1.0));
  r.t = (r.mean_a - r.mean_b) / se;
  const auto ti = tails_and_interval(r.t, r.df, se, conf_level);
  r.p = ti.p;
  r.p_less = ti.p_less;
  r.p_greater = ti.p_greater;
  r.ci_low = ti.ci_low;
  r.ci_high = ti.ci_high;
  r.conf_level = conf_level;
  return r;
}

PairedResult paired_t_test(std::span<const double> a, std::span<const double> b, double conf_level) {
  require_conf_level(conf_level);
  if (a.size() != b.size())
    throw std::invalid_argument("paired t-test: samples differ in length (" + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + ")");
  if (a.size() < 2) throw std::invalid_argument("paired t-test: not enough pairs (need 2)");
  require_finite(a, "paired t-test, first sample");
  require_finite(b, "paired t-test, second sample");
  // R: the one-sample test of the differences a - b.
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  PairedResult r;
  r.n = d.size();
  r.mean_diff = mean(d);
  const double n = static_cast<double>(r.n);
  const double se = std::sqrt(variance(d) / n);
  if (se == 0.0 || se < 10.0 * std::numeric_limits<double>::epsilon() * std::abs(r.mean_diff))
    throw std::invalid_argument("paired t-test: data are essentially constant (all differences equal)");
  r.df = n - 1.0;
  r.t = r.mean_diff / se;
  const auto ti = tails_and_interval(r.t, r.df, se, conf_level);
  r.p = ti.p;
  r.ci_low = ti.ci_low;
  r.ci_high = ti.ci_high;
  r.conf_level = conf_level;
  return r;
}

}  // namespace pdr::stats
