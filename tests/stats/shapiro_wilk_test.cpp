#include "stats/shapiro_wilk.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "tests/stats/reference_cases.hpp"

using pdr::stats::shapiro_wilk;
using pdr::stats::testing::p_agrees;

namespace {
/// n standard normal scores from the Park-Miller generator (seed 12345) through the normal
/// quantile; R: s <- (16807 * s) %% 2147483647; qnorm(s / 2147483647).
std::vector<double> park_miller_normal(std::size_t n) {
  std::vector<double> z(n);
  std::int64_t s = 12345;
  for (double& v : z) {
    s = (16807 * s) % 2147483647;
    v = boost::math::quantile(boost::math::normal(), static_cast<double>(s) / 2147483647.0);
  }
  return z;
}

void check_against_r(const std::vector<double>& x, double W, double p) {
  const auto r = shapiro_wilk(x);
  INFO("n=" << x.size() << " W=" << r.W << " p=" << r.p);
  CHECK(r.n == x.size());
  CHECK(std::abs(r.W - W) <= 1e-9);
  CHECK(p_agrees(r.p, p));
}
}  // namespace

TEST_CASE("Shapiro-Wilk agrees with R on every reference case", "[shapiro][shared]") {
  const auto& cases = pdr::stats::testing::stats_reference().at("shapiro_wilk");
  REQUIRE(cases.size() == 16);
  for (const auto& c : cases) {
    const auto x = c.at("x").get<std::vector<double>>();
    const double W = c.at("W").get<double>(), p = c.at("p").get<double>();
    INFO(c.at("name").get<std::string>() << " n=" << x.size());
    const auto r = shapiro_wilk(x);
    CHECK(r.n == x.size());
    CHECK(std::abs(r.W - W) <= 1e-9);
    INFO("p=" << r.p << " R p=" << p);
    CHECK(p_agrees(r.p, p));
  }
}

TEST_CASE("Shapiro-Wilk rejects sizes outside 3..5000", "[shapiro]") {
  CHECK_THROWS_WITH(shapiro_wilk(std::vector<double>{1.0, 2.0}), Catch::Contains("between 3 and 5000, got 2"));
  CHECK_THROWS_AS(shapiro_wilk(std::vector<double>{}), std::invalid_argument);
  std::vector<double> big(5001);
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<double>(i % 97);
  CHECK_THROWS_WITH(shapiro_wilk(big), Catch::Contains("got 5001"));
}

TEST_CASE("Shapiro-Wilk rejects identical values and non-finite input", "[shapiro]") {
  CHECK_THROWS_WITH(shapiro_wilk(std::vector<double>{2.5, 2.5, 2.5, 2.5}), Catch::Contains("identical"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(shapiro_wilk(std::vector<double>{1.0, nan, 2.0, 3.0}), Catch::Contains("value 2 is not finite"));
  CHECK_THROWS_AS(shapiro_wilk(std::vector<double>{1.0, INFINITY, 2.0}), std::invalid_argument);
}

// Expected values below: R 4.2.2 (Debian r-base-core) shapiro.test() on the same data,
// printed with sprintf("%.17g").
TEST_CASE("Shapiro-Wilk agrees with R at n = 5000 (large-sample branch)", "[shapiro]") {
  const auto z = park_miller_normal(5000);
  check_against_r(z, 0.99957051775892425, 0.3453983373775521);
  std::vector<double> skewed(z.size()), tied(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) {
    skewed[i] = std::exp(z[i]);                    // lognormal: p far in the tail
    tied[i] = std::floor(z[i] * 2.0 + 0.5) / 2.0;  // 16 distinct values
  }
  check_against_r(skewed, 0.58382521652210895, 3.1246447347799909e-76);
  check_against_r(tied, 0.97899562076417967, 1.4219126938236582e-26);
}

TEST_CASE("Shapiro-Wilk agrees with R around the small-sample branches", "[shapiro]") {
  check_against_r({1.0, 1.0, 2.0}, 0.75, 0.0);  // n = 3 exact p, clamped at 0 for the minimum W
  check_against_r({0.1, 0.4, 0.5, 2.0}, 0.80591539328110484, 0.11325860940824167);  // n = 4: one polynomial coefficient
  check_against_r({1.0, 1.0, 2.0, 2.0, 2.0, 3.0}, 0.86626154784207465, 0.21170547883629492);  // n = 6, ties
  const std::vector<double> x11{3.1, 2.4, 5.6, 1.0, 2.2, 2.9, 3.3, 8.7, 2.5, 2.6, 3.0};
  check_against_r(x11, 0.76906285051240186, 0.0036900944247893414);  // n = 11: last small-n p
  auto x12 = x11;
  x12.push_back(4.4);
  check_against_r(x12, 0.81542635019351228, 0.01410664569365396);  // n = 12: first large-n p
  // A range below 1e-10 is rescaled as R does, not rejected.
  check_against_r({1.0, 1.0 + 1.0 * 1e-12, 1.0 + 3.0 * 1e-12, 1.0 + 7.0 * 1e-12}, 0.9202176029842114,
                  0.53816753079255697);
}
