#include "stats/multiple_comparisons.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

using pdr::stats::hedges_g;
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

TEST_CASE("Hedges' g", "[hedges]") {
  const std::vector<double> a{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> b{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  // R: (mean(a) - mean(b)) / sqrt(((na-1) var(a) + (nb-1) var(b)) / (na+nb-2)) * (1 - 3/(4(na+nb)-9))
  CHECK(std::abs(hedges_g(a, b) - 0.5410703865078641) <= 1e-12);
  CHECK(std::abs(hedges_g(b, a) + 0.5410703865078641) <= 1e-12);  // antisymmetric
  CHECK_THROWS_WITH(hedges_g(std::vector<double>{1, 1}, std::vector<double>{2, 2}), Catch::Contains("constant"));
  CHECK_THROWS_AS(hedges_g(std::vector<double>{1}, b), std::invalid_argument);
}
