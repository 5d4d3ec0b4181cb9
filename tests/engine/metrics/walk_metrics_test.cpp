#include "engine/metrics/walk_metrics.hpp"

#include <catch2/catch.hpp>

using namespace pdr::engine;

TEST_CASE("EP and ED follow eqs. (30)-(31) on horizontal positions", "[engine][metrics]") {
  // A 3-4-5 path that ends 1 m from the start, with vertical motion that must not count.
  const std::vector<Vec3> p{{0, 0, 0}, {3, 0, 0.5}, {3, 4, 0.2}, {3, 1, 0.0}};
  const auto m = compute_metrics(p, 10.0);
  CHECK(m.D_E == Approx(10.0));
  CHECK(m.D_if == Approx(std::hypot(3.0, 1.0)));
  CHECK(*m.EP == Approx(std::hypot(3.0, 1.0) / 10.0));
  CHECK(*m.ED == Approx(0.0).margin(1e-15));
  CHECK(*compute_metrics(p, 8.0).ED == Approx(-0.25));  // walked more than the truth: negative
  CHECK(m.displacement_3d == Approx(std::hypot(3.0, 1.0)));
}
