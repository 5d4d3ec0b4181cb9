#include "stats/nonparametric.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "tests/stats/reference_cases.hpp"

using pdr::stats::mann_whitney_u;
using pdr::stats::wilcoxon_signed_rank;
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

TEST_CASE("Mann-Whitney U agrees with R on the wilcox.test example (ties in b) and in the far tail", "[mannwhitney]") {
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
  check_against_r(b, a, 61.5, 0.014427449381404623);       // U_b = n_a n_b - U_a, same p
  check_against_r({1.0, 3.0}, {2.0, 4.0, 0.0}, 3.0, 1.0);  // U = n_a n_b / 2: no correction, p = 1
  check_against_r({1.0}, {2.0}, 0.0, 1.0);                 // |z| below the continuity correction
}

TEST_CASE("Mann-Whitney U rejects empty, identical and non-finite samples", "[mannwhitney]") {
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{}, std::vector<double>{1.0}),
                    Catch::Contains("first sample is empty"));
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{1.0}, std::vector<double>{}),
                    Catch::Contains("second sample is empty"));
  // All values tied: the variance of U is zero (R returns p = NaN).
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{2.0, 2.0}, std::vector<double>{2.0}),
                    Catch::Contains("identical"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(mann_whitney_u(std::vector<double>{1.0, nan}, std::vector<double>{1.0}),
                    Catch::Contains("not finite"));
}

// Signed-rank test, R's wilcox.test(a, b, paired = TRUE) (defaults: exact for n < 50 without ties
// or zeros, else normal approximation with tie and continuity correction, zeros dropped). R is
// not installed where these were written: p values are Debian python3 scipy 1.10.1
// scipy.stats.wilcoxon(a, b, zero_method="wilcox", correction=True, alternative="two-sided",
// method="exact" or "approx" as R chooses), which follows the same rules; V (R's statistic, the
// positive-rank sum; scipy reports min(V+, V-)) from scipy.stats.rankdata; the small cases are
// also worked by hand beside them.
namespace {
void check_signed_rank(const std::vector<double>& a, const std::vector<double>& b, std::size_t n, std::size_t zeros,
                       double V, bool exact, double p) {
  const auto r = wilcoxon_signed_rank(a, b);
  INFO("n=" << r.n << " V=" << r.V << " p=" << r.p << " exact=" << r.exact);
  CHECK(r.n == n);
  CHECK(r.zeros == zeros);
  CHECK(r.V == V);  // half-integers: exact in double
  CHECK(r.exact == exact);
  CHECK(r.p == Approx(p).epsilon(1e-9));  // relative, also in the far tail
}
std::vector<double> zeros_of(std::size_t n) { return std::vector<double>(n, 0.0); }
}  // namespace

TEST_CASE("Wilcoxon signed-rank: exact p as R for small samples without ties", "[wilcoxon]") {
  // R's ?wilcox.test example (depression scale, x = first, y = second): "V = 40, p-value =
  // 0.03906". By hand: the negative differences -0.08 and -0.147 have ranks 2 and 3, V = 45 - 5;
  // P(V >= 40) = P(V <= 5) = 10 / 2^9 (subsets of 1..9 summing to at most 5), p = 20 / 512.
  const std::vector<double> x{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  check_signed_rank(x, y, 9, 0, 40.0, true, 0.0390625);
  check_signed_rank(y, x, 9, 0, 5.0, true, 0.0390625);  // V' = n (n + 1) / 2 - V, same p
  // Three positive differences: P(V = 6) = 1/8, p = 1/4 (by hand; scipy 0.25).
  check_signed_rank({1, 2, 3}, zeros_of(3), 3, 0, 6.0, true, 0.25);
  // n = 49 (the largest exact case), ranks 4 and 11 negative: V = 1225 - 15; scipy 4.867217739956686e-13.
  std::vector<double> d(49);
  std::iota(d.begin(), d.end(), 1.0);
  d[3] = -d[3];
  d[10] = -d[10];
  check_signed_rank(d, zeros_of(49), 49, 0, 1210.0, true, 4.867217739956686e-13);
}

TEST_CASE("Wilcoxon signed-rank: normal approximation as R with ties, zeros or n >= 50", "[wilcoxon]") {
  // Ties: |d| ranks 1.5, 1.5, 4, 4, 4, 7, 7, 7, 9, 10; negative ranks 1.5 + 4: V = 49.5. By hand:
  // sigma^2 = 10 11 21 / 24 - (6 + 24 + 24) / 48 = 95.125, z = (22 - 0.5) / 9.7532 = 2.2044.
  check_signed_rank({1, 2, 2, 3, 3, 3, -1, 4, 5, -2}, zeros_of(10), 10, 0, 49.5, false, 0.02749596793801716);
  // Two zeros dropped (R >= 4.0 ranks after dropping them): n = 8, V = 36 - (1 + 7) = 28,
  // sigma^2 = 8 9 17 / 24 = 51, z = 9.5 / 7.1414 = 1.3303.
  check_signed_rank({0, 0, 1.5, 2.5, -0.5, 3.5, 4.5, 5.5, -6.5, 7.5}, zeros_of(10), 8, 2, 28.0, false,
                    0.18343061898217816);
  // n = 60 without ties: numpy default_rng(7).normal(0.3, 1, 60), rounded to 6 decimals.
  const std::vector<double> a60{
      0.30123,   0.598746,  0.025862,  -0.590592, -0.154671, -0.691647, 0.360144,  1.640215,  -0.192207, -0.320475,
      0.789842,  0.656887,  0.405414,  -0.630468, 0.270748,  0.995303,  -1.044215, -0.157616, -1.601223, -0.989538,
      -1.541735, 0.064909,  -0.967446, 0.571264,  0.456751,  0.113069,  -2.21676,  -0.238693, 0.251499,  0.413309,
      -1.230136, -0.177753, -0.678519, -0.508837, 1.360899,  -0.507535, 0.267478,  1.18439,   -0.2836,   0.188298,
      0.410464,  0.363782,  -0.925056, 0.37614,   1.658823,  -1.247145, 1.159383,  0.419354,  -0.34147,  2.300417,
      1.06226,   -0.899289, 0.374516,  0.87669,   0.111218,  0.98291,   0.233483,  0.967248,  1.738523,  -0.375662};
  check_signed_rank(a60, zeros_of(60), 60, 0, 1035.0, false, 0.3790155860994755);
}

TEST_CASE("Wilcoxon signed-rank rejects unequal lengths, all-zero differences and non-finite values", "[wilcoxon]") {
  CHECK_THROWS_WITH(wilcoxon_signed_rank(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0}),
                    Catch::Contains("length"));
  // R: V = 0, p-value = NA ("cannot compute exact p-value with zeroes").
  CHECK_THROWS_WITH(wilcoxon_signed_rank(std::vector<double>{1.0, 2.0}, std::vector<double>{1.0, 2.0}),
                    Catch::Contains("zero"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(wilcoxon_signed_rank(std::vector<double>{1.0, nan}, std::vector<double>{1.0, 2.0}),
                    Catch::Contains("not finite"));
}
