#include "stats/nonparametric.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "tests/stats/reference_cases.hpp"

using pdr::stats::mann_whitney_u;
using pdr::stats::testing::p_agrees;

// Expected values: R 4.2.2 (Debian r-base-core) wilcox.test(a, b, exact = FALSE, correct = TRUE),
// statistic W and p.value printed with sprintf("%.17g"). SciPy's mannwhitneyu(a, b,
// use_continuity=True, alternative="two-sided", method="asymptotic") gives the same values.
namespace {
void check_against_r(const std::vector<double>& a, const std::vector<double>& b, double W, double p) {
  const auto r = mann_whitney_u(a, b);
  INFO("U=" << r.U << " p=" << r.p);
  CHECK(r.n_a == a.size());
  CHECK(r.n_b == b.size());
  CHECK(r.U == W);  // half-integers: exact in double
  CHECK(p_agrees(r.p, p));
}
}  // namespace

TEST_CASE("Mann-Whitney U agrees with R without ties", "[mannwhitney]") {
  const std::vector<double> a{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> b{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  check_against_r(a, b, 58.0, 0.13291945818531886);  // b has ties (1.06, 1.29) too
  std::vector<double> low(30), high(30);
  std::iota(low.begin(), low.end(), 1.0);
  std::iota(high.begin(), high.end(), 31.0);
  check_against_r(low, high, 0.0, 3.0198593591621506e-11);  // complete separation: far tail
}

TEST_CASE("Mann-Whitney U agrees with R with ties and with U at its centre", "[mannwhitney]") {
  const std::vector<double> a{1, 2, 2, 3, 3, 3, 4, 5}, b{3, 3, 4, 4, 5, 6, 6, 7, 8};
  check_against_r(a, b, 10.5, 0.014427449381404623);
  check_against_r(b, a, 61.5, 0.014427449381404623);  // U_b = n_a n_b - U_a, same p
  check_against_r({1.0, 3.0}, {2.0, 4.0, 0.0}, 3.0, 1.0);  // U = n_a n_b / 2: no correction, p = 1
  check_against_r({1.0}, {2.0}, 0.0, 1.0);               // |z| below the continuity correction
}

TEST_CASE("Mann-Whitney U rejects empty, identical and non-finite samples", "[mannwhitney]") {
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{}, std::vector<double>{1.0}), Catch::Contains("first sample is empty"));
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{1.0}, std::vector<double>{}), Catch::Contains("second sample is empty"));
  // All values tied: the variance of U is zero (R returns p = NaN).
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{2.0, 2.0}, std::vector<double>{2.0}), Catch::Contains("identical"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{1.0, nan}, std::vector<double>{1.0}), Catch::Contains("not finite"));
}
