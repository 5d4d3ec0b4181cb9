#include "stats/descriptive.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using pdr::stats::describe;

// Expected values: R 4.2.2 mean, sd, median, quantile (type 7), IQR, min, max, %.17g.
TEST_CASE("describe matches R on an odd-sized sample", "[descriptive]") {
  const auto d = describe(std::vector<double>{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30});
  CHECK(d.n == 9);
  CHECK(std::abs(d.mean - 1.7666666666666666) <= 1e-15);
  CHECK(std::abs(d.sd - 0.71559415872406329) <= 1e-15);
  CHECK(d.median == 1.68);
  CHECK(std::abs(d.q1 - 1.55) <= 1e-15);
  CHECK(std::abs(d.q3 - 1.8799999999999999) <= 1e-15);
  CHECK(std::abs(d.iqr - 0.32999999999999985) <= 1e-15);
  CHECK(d.min == 0.5);
  CHECK(d.max == 3.06);
}

TEST_CASE("describe matches R on an even-sized sample (interpolated quartiles)", "[descriptive]") {
  const auto d = describe(std::vector<double>{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14});
  CHECK(std::abs(d.mean - 1.3403750000000001) <= 1e-15);
  CHECK(std::abs(d.sd - 0.8575426582475566) <= 1e-15);
  CHECK(std::abs(d.median - 1.0600000000000001) <= 1e-15);
  CHECK(std::abs(d.q1 - 0.82024999999999992) <= 1e-15);
  CHECK(std::abs(d.q3 - 1.48) <= 1e-15);
  CHECK(std::abs(d.iqr - 0.65975000000000006) <= 1e-15);
}

TEST_CASE("describe edge cases", "[descriptive]") {
  const auto one = describe(std::vector<double>{4.0});
  CHECK(one.sd == 0.0);
  CHECK(one.median == 4.0);
  CHECK(one.q1 == 4.0);
  CHECK_THROWS_WITH(describe(std::vector<double>{}), Catch::Contains("empty"));
  CHECK_THROWS_WITH(describe(std::vector<double>{1.0, std::nan("")}), Catch::Contains("not finite"));
  CHECK_THROWS_AS(pdr::stats::quantile_sorted(std::vector<double>{1.0}, 1.5), std::invalid_argument);
  // Mean with a long-double sum: exact for values whose naive double sum rounds.
  CHECK(pdr::stats::mean(std::vector<double>{1e16, 1.0, -1e16, 1.0}) == 0.5);
}
