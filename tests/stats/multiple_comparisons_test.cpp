#include "stats/multiple_comparisons.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using pdr::stats::holm_adjust;

// Expected values: R 4.2.2 (Debian r-base-core), printed with sprintf("%.17g").
TEST_CASE("Holm adjustment equals R's p.adjust(p, \"holm\")", "[holm]") {
  // Unsorted input with a tie: adjusted values come back in input order, monotone in p.
  const auto adj = holm_adjust(std::vector<double>{0.01, 0.04, 0.03, 0.005, 0.5, 0.04});
  const std::vector<double> r{0.050000000000000003, 0.12, 0.12, 0.029999999999999999, 0.5, 0.12};
  REQUIRE(adj.size() == r.size());
  for (std::size_t i = 0; i < r.size(); ++i) CHECK(std::abs(adj[i] - r[i]) <= 1e-15);
  const auto capped = holm_adjust(std::vector<double>{0.2, 0.9, 0.6});  // capped at 1
  CHECK(std::abs(capped[0] - 0.60000000000000009) <= 1e-15);
  CHECK(capped[1] == 1.0);
  CHECK(capped[2] == 1.0);
  CHECK(holm_adjust(std::vector<double>{}).empty());
}

TEST_CASE("Holm adjustment rejects values that are not probabilities", "[holm]") {
  CHECK_THROWS_WITH(holm_adjust(std::vector<double>{0.1, 1.5}), Catch::Contains("p-value 2"));
  CHECK_THROWS_AS(holm_adjust(std::vector<double>{std::nan("")}), std::invalid_argument);
}
