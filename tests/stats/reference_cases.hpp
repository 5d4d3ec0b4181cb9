#pragma once
// R 4.2 reference values (stats_reference.json of the shared reference files), loaded once for the stats tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/shared_data.hpp"

namespace pdr::stats::testing {

inline const nlohmann::json& stats_reference() {
  static const nlohmann::json doc = [] {
    const std::string path = pdr::test::shared_file("spec/stats_reference.json");
    std::ifstream in(path);
    if (!in) FAIL("cannot read reference file " << path);
    return nlohmann::json::parse(in);
  }();
  return doc;
}

/// The tolerance for p-values: 1e-9 absolute or 1e-7 relative.
inline bool p_agrees(double actual, double expected) {
  return std::abs(actual - expected) <= 1e-9 || std::abs(actual - expected) <= 1e-7 * std::abs(expected);
}

}  // namespace pdr::stats::testing
