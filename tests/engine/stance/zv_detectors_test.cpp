#include "engine/stance/zv_detectors.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pdr::engine;

TEST_CASE("adaptive split: Otsu's split of log10 T, worked by hand", "[engine][zv][adaptive]") {
  // log10 T = {0, 0, 1, 1, 3, 3}. Between-class n0 n1 (m0 - m1)^2: split after 2 values
  // 2 * 4 * (0 - 2)^2 = 32, after 4 values 4 * 2 * (0.5 - 3)^2 = 50: the split lies between
  // 1 and 3, at log10 G = 2; the classes' means differ by 2.5 decades.
  const auto s = adaptive_split({1.0, 1.0, 10.0, 10.0, 1000.0, 1000.0}, 0.0);
  REQUIRE(s.two_classes);
  CHECK(s.threshold == Approx(100.0).epsilon(1e-12));
  CHECK(s.separation_dec == Approx(2.5).epsilon(1e-12));
  CHECK(s.stance_fraction == Approx(4.0 / 6.0));
  const auto labels = labels_below({1.0, 1.0, 10.0, 10.0, 1000.0, 1000.0}, s.threshold);
  CHECK(labels == std::vector<std::uint8_t>{1, 1, 1, 1, 0, 0});
}

TEST_CASE("adaptive split: the offset shifts the split in decades, T = 0 (SHOE's tail) stays out of the split",
          "[engine][zv][adaptive]") {
  CHECK(adaptive_split({1.0, 1.0, 10.0, 10.0, 1000.0, 1000.0}, -0.5).threshold ==
        Approx(std::pow(10.0, 1.5)).epsilon(1e-12));
  // {0, 1, 1000}: only log10 = {0, 3} split, at 1.5; the zero is below any split (stance).
  const auto s = adaptive_split({0.0, 1.0, 1000.0}, 0.0);
  CHECK(s.threshold == Approx(std::pow(10.0, 1.5)).epsilon(1e-12));
  CHECK(s.stance_fraction == Approx(2.0 / 3.0));
}

TEST_CASE("adaptive split: one distinct value, or none, is not two classes", "[engine][zv][adaptive]") {
  CHECK_FALSE(adaptive_split({5.0, 5.0, 5.0}, 0.0).two_classes);
  CHECK_FALSE(adaptive_split({0.0, 0.0}, 0.0).two_classes);
  CHECK_FALSE(adaptive_split({}, 0.0).two_classes);
}

TEST_CASE("adaptive split: a rescaled statistic (another unit) gives the same labels", "[engine][zv][adaptive]") {
  const std::vector<double> T{3.0, 4.0, 2.5, 800.0, 1200.0, 5.0, 900.0, 2.0, 3.5, 1500.0};
  const auto a = adaptive_split(T, 0.0);
  std::vector<double> scaled;
  for (const double x : T) scaled.push_back(x * 1e6);
  const auto b = adaptive_split(scaled, 0.0);
  CHECK(b.threshold == Approx(a.threshold * 1e6).epsilon(1e-12));
  CHECK(labels_below(T, a.threshold) == labels_below(scaled, b.threshold));
}

TEST_CASE("stride threshold: the period is the autocorrelation's peak and G sits offset above the stride minima",
          "[engine][zv][adaptive]") {
  // A square gait at dt = 0.01 s: 60 samples of stride (period 0.6 s), 20 at 1e4 then 40 at 1e9.
  std::vector<double> T;
  for (int stride = 0; stride < 20; ++stride)
    for (int k = 0; k < 60; ++k) T.push_back(k < 20 ? 1e4 : 1e9);
  // lags 0.4 .. 1.0 s: a perfectly periodic signal correlates as well at 1.2 s, 1.8 s, ...
  const auto s = stride_threshold(T, 0.01, 0.75, 0.5, 0.4, 1.0);
  CHECK(s.period_s == Approx(0.6).epsilon(1e-12));
  // every window of 60 samples holds a stance, so every minimum is 4 decades: G = 10^4.5
  CHECK(s.threshold == Approx(std::pow(10.0, 4.5)).epsilon(1e-9));
  CHECK(s.windows == 39);  // (1200 - 60) / 30 + 1
  // no positive value: no threshold
  CHECK(stride_threshold(std::vector<double>(10, 0.0), 0.01, 0.75, 0.5).threshold == 0.0);
}
