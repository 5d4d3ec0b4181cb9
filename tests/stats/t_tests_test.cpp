#include "stats/t_tests.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "tests/stats/reference_cases.hpp"

using pdr::stats::paired_t_test;
using pdr::stats::welch_t_test;
using pdr::stats::testing::p_agrees;

TEST_CASE("Welch t-test agrees with R on every reference pair", "[welch][shared]") {
  const auto& cases = pdr::stats::testing::stats_reference().at("welch");
  REQUIRE(cases.size() == 10);
  for (const auto& c : cases) {
    const auto a = c.at("a").get<std::vector<double>>(), b = c.at("b").get<std::vector<double>>();
    INFO(c.at("name").get<std::string>());
    const auto r = welch_t_test(a, b);
    CHECK(r.n_a == a.size());
    CHECK(r.n_b == b.size());
    CHECK(std::abs(r.t - c.at("t").get<double>()) <= 1e-9);
    CHECK(std::abs(r.df - c.at("df").get<double>()) <= 1e-9 * c.at("df").get<double>());
    CHECK(p_agrees(r.p, c.at("p").get<double>()));
    CHECK(std::abs(r.ci_low - c.at("ci_lo").get<double>()) <= 1e-8);
    CHECK(std::abs(r.ci_high - c.at("ci_hi").get<double>()) <= 1e-8);
    // One-sided p-values partition the two-sided one.
    CHECK(std::abs(r.p_less + r.p_greater - 1.0) <= 1e-12);
    CHECK(std::abs(2.0 * std::min(r.p_less, r.p_greater) - r.p) <= 1e-12);
  }
}

// Expected values in the cases below: R 4.2.2 (Debian r-base-core) t.test(), printed with
// sprintf("%.17g"). Samples a, b: a small paired fixture.
const std::vector<double> kA{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> kB{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

TEST_CASE("Welch t-test one-sided p and other confidence levels agree with R", "[welch]") {
  const auto r = welch_t_test(kA, kB, 0.90);
  CHECK(p_agrees(r.p_less, 0.87705858073341458));           // alternative = "less"
  CHECK(p_agrees(r.p_greater, 0.1229414192665854));         // alternative = "greater"
  CHECK(std::abs(r.ci_low - -0.1942688967947078) <= 1e-8);  // conf.level = 0.9
  CHECK(std::abs(r.ci_high - 1.0580466745724852) <= 1e-8);
  CHECK(r.conf_level == 0.90);
  // Large t, small p: the tail comes from the cdf, not from 1 - cdf.
  const auto big = welch_t_test(std::vector<double>{10, 10.1, 10.2, 9.9}, std::vector<double>{0, 0.1, -0.1, 0.05});
  CHECK(std::abs(big.t - 129.6962002058124) <= 1e-9);
  CHECK(std::abs(big.df - 5.2032786885246001) <= 1e-9 * 5.2032786885246001);
  CHECK(p_agrees(big.p, 2.4666231069228147e-10));
}

TEST_CASE("Welch t-test edge cases follow R", "[welch]") {
  // One constant sample is fine in R: df = n_other - 1.
  const std::vector<double> constant{2.0, 2.0, 2.0, 2.0}, varied{1.0, 2.5, 3.0, 4.5, 2.0};
  const auto r = welch_t_test(constant, varied);
  CHECK(std::abs(r.t - -1.0366421106976322) <= 1e-9);
  CHECK(std::abs(r.df - 4.0) <= 4e-9);
  CHECK(p_agrees(r.p, 0.35845634462296422));
  CHECK(std::abs(r.ci_low - -2.2069837853659955) <= 1e-8);
  CHECK(std::abs(r.ci_high - 1.0069837853659953) <= 1e-8);
  // Both constant: R stops with "data are essentially constant".
  CHECK_THROWS_WITH(welch_t_test(constant, std::vector<double>{5.0, 5.0}), Catch::Contains("essentially constant"));
  CHECK_THROWS_WITH(welch_t_test(constant, constant), Catch::Contains("essentially constant"));
  CHECK_THROWS_WITH(welch_t_test(std::vector<double>{1.0}, varied), Catch::Contains("first sample"));
  CHECK_THROWS_WITH(welch_t_test(varied, std::vector<double>{1.0}), Catch::Contains("second sample"));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(welch_t_test(varied, std::vector<double>{1.0, nan, 2.0}), Catch::Contains("value 2 is not finite"));
  CHECK_THROWS_AS(welch_t_test(varied, varied, 1.0), std::invalid_argument);
}

TEST_CASE("Paired t-test agrees with R", "[paired]") {
  const auto r = paired_t_test(kA, kB);
  CHECK(r.n == 9);
  CHECK(std::abs(r.mean_diff - 0.43188888888888888) <= 1e-12);
  CHECK(std::abs(r.t - 3.0353754156485913) <= 1e-9);
  CHECK(r.df == 8.0);
  CHECK(p_agrees(r.p, 0.016176627434908095));
  CHECK(std::abs(r.ci_low - 0.10377871227216852) <= 1e-8);
  CHECK(std::abs(r.ci_high - 0.75999906550560925) <= 1e-8);
}

TEST_CASE("Paired t-test edge cases", "[paired]") {
  const std::vector<double> a{1.0, 2.0, 3.0}, b{0.0, 1.0, 2.0};
  CHECK_THROWS_WITH(paired_t_test(a, b), Catch::Contains("essentially constant"));  // as R
  CHECK_THROWS_WITH(paired_t_test(a, a), Catch::Contains("essentially constant"));  // R: t = NaN
  CHECK_THROWS_WITH(paired_t_test(a, std::vector<double>{1.0, 2.0}), Catch::Contains("differ in length"));
  CHECK_THROWS_WITH(paired_t_test(std::vector<double>{1.0}, std::vector<double>{2.0}), Catch::Contains("not enough"));
  CHECK_THROWS_WITH(paired_t_test(a, std::vector<double>{1.0, INFINITY, 2.0}), Catch::Contains("not finite"));
}
