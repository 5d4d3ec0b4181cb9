#pragma once
// A named figure of experiments::TruthFigures, failing the test when it is absent.
#include <catch2/catch.hpp>
#include <string>

#include "experiments/truth_report.hpp"

namespace pdr::test {

inline double figure(const experiments::TruthFigures& f, const std::string& key) {
  for (const auto& [k, v] : f)
    if (k == key) return v;
  FAIL("no figure " << key);
  return 0.0;
}

}  // namespace pdr::test
