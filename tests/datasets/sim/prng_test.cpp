#include "datasets/sim/prng.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace pdr::datasets::sim;

TEST_CASE("splitmix64 matches its published reference output", "[sim]") {
  std::uint64_t state = 0;
  CHECK(splitmix64(state) == 0xE220A8397B1DCDAFULL);
  CHECK(splitmix64(state) == 0x6E789E6AA1B965F4ULL);
}

TEST_CASE("streams are reproducible, keyed, and normal draws are standard", "[sim]") {
  Rng a{1, 2, 3}, b{1, 2, 3}, c{1, 2, 4};
  CHECK(a.next() == b.next());
  CHECK(a.next() != c.next());
  Rng r{42};
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  CHECK(std::abs(sum / n) < 0.01);
  CHECK(std::sqrt(sum2 / n) == Approx(1.0).epsilon(0.01));
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform();
    CHECK((u >= 0.0 && u < 1.0));
  }
}
