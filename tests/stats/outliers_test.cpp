#include "stats/outliers.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using pdr::stats::OutlierRule;
using pdr::stats::remove_outliers;

namespace {
// 19 values 10, 10.1, ..., 10.9, 10, ... and one far value: mean 11.6 and sd 5.28 from the full
// group (one pass, R), so 3 sd = 15.8 catches only the far value.
std::vector<double> group_with_outlier() {
  std::vector<double> x;
  for (int i = 0; i < 19; ++i) x.push_back(10.0 + 0.1 * (i % 10));
  x.insert(x.begin() + 7, 34.0);
  return x;
}
}  // namespace

TEST_CASE("3-sigma rule removes the far value in one pass and records it", "[outliers]") {
  const auto x = group_with_outlier();
  const auto r = remove_outliers(x);
  REQUIRE(r.removed_index == std::vector<std::size_t>{7});
  CHECK(r.removed_values == std::vector<double>{34.0});
  CHECK(r.kept.size() == 19);
  CHECK(r.kept[7] == x[8]);  // input order kept
  double sum = 0.0;
  for (double v : x) sum += v;
  CHECK(std::abs(r.center - sum / 20.0) <= 1e-12);
  // R: sd(x) = 5.278404364159585 (n - 1 in the denominator; numpy x.std(ddof=1) gives the same).
  CHECK(r.scale == Approx(5.278404364159585).epsilon(1e-14));
  // Each kept value lies within 3 sd, the removed one beyond.
  for (double v : r.kept) CHECK(std::abs(v - r.center) <= 3.0 * r.scale);
  CHECK(std::abs(34.0 - r.center) > 3.0 * r.scale);
}

TEST_CASE("3-sigma rule uses R's sd (n - 1): a value n and n - 1 decide differently is kept", "[outliers]") {
  // x = 1, 2, ..., 19, 34: mean 11.2, |34 - 11.2| = 22.8. R's sd(x) (n - 1) = 7.6681158050723255,
  // 3 sd = 23.004 > 22.8: kept. The population sd (n) = 7.473954776421918, 3 sd = 22.42 < 22.8:
  // a rule with n would remove it. Values: Debian python3 numpy std(ddof=1) and std(ddof=0).
  std::vector<double> x;
  for (int i = 1; i <= 19; ++i) x.push_back(i);
  x.push_back(34.0);
  const auto r = remove_outliers(x);
  CHECK(r.center == Approx(11.2).epsilon(1e-15));
  CHECK(r.scale == Approx(7.6681158050723255).epsilon(1e-14));
  CHECK(r.removed_index.empty());
  CHECK(r.kept.size() == 20);
  // One step further out (34 -> 34.5: 3 sd (n - 1) = 23.24 < |34.5 - 11.225| = 23.275): removed.
  x.back() = 34.5;
  CHECK(remove_outliers(x).removed_index == std::vector<std::size_t>{19});
}

TEST_CASE("k is configurable and a smaller k removes more", "[outliers]") {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 30};
  const auto k3 = remove_outliers(x, {OutlierRule::kMeanSd, 3.0});
  const auto k1 = remove_outliers(x, {OutlierRule::kMeanSd, 1.0});
  CHECK(k3.removed_index.empty());  // 30 inflates the sd: 3 sd does not reach it (masking)
  CHECK(k1.removed_index == std::vector<std::size_t>{9});
  CHECK(remove_outliers(x, {OutlierRule::kNone, 3.0}).kept == x);
}

TEST_CASE("median/MAD variant is robust to the masking of the mean/sd rule", "[outliers]") {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 30};
  const auto r = remove_outliers(x, {OutlierRule::kMedianMad, 3.0});
  CHECK(r.center == 5.5);
  CHECK(std::abs(r.scale - 1.4826 * 2.5) <= 1e-12);  // R: mad(x) = 3.7065
  CHECK(r.removed_index == std::vector<std::size_t>{9});
}

TEST_CASE("outlier removal edge cases", "[outliers]") {
  const std::vector<double> constant{2.0, 2.0, 2.0};
  CHECK(remove_outliers(constant).kept == constant);  // zero scale: nothing is an outlier
  CHECK(remove_outliers(std::vector<double>{}).kept.empty());
  CHECK(remove_outliers(std::vector<double>{5.0}).kept.size() == 1);
  CHECK_THROWS_AS(remove_outliers(std::vector<double>{1.0, std::nan("")}), std::invalid_argument);
  CHECK_THROWS_AS(remove_outliers(constant, {OutlierRule::kMeanSd, 0.0}), std::invalid_argument);
}
