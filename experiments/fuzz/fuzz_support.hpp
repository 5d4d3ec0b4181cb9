#pragma once
// Shared by the libFuzzer targets: run every registered algorithm on what a loader accepted and
// check the run's contract (engine/algorithm.hpp): data problems come back as diag.failure,
// a successful run has one finite position per sample. A broken contract aborts (a finding).
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/registry.hpp"

namespace pdr::fuzz {

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what);
  std::abort();
}

/// Each algorithm with `settings` (key, SI value; unknown keys skipped) and an alignment short
/// enough for the few rows a fuzz input holds.
inline void run_all_algorithms(const engine::ImuSeries& imu,
                               const std::vector<std::pair<std::string_view, double>>& settings = {}) {
  for (auto make : engine::algorithm_factories()) {
    auto a = make();
    for (const auto& [key, value] : settings) a->set_parameter(key, value);
    a->set_parameter("alignment.samples", 4);
    a->set_parameter("stance.window", 3);
    const auto r = a->run(imu);
    if (!r.ok()) continue;
    if (r.n_pos.size() != imu.size()) finding("successful run without one position per sample");
    for (const auto& p : r.n_pos)
      if (!p.allFinite()) finding("successful run with a non-finite position");
  }
}

}  // namespace pdr::fuzz
