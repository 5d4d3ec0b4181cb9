#pragma once
// A small sweep config and the line of the error a config raises, for the config tests.
#include <string>

#include "datasets/input_error.hpp"
#include "experiments/config.hpp"

namespace pdr::test {

inline const std::string kHead =
    "datasets:\n"
    "  - kind: simulated\n"
    "    walks: 3\n"
    "algorithms:\n"
    "  - {label: A, id: 9IEZ}\n";

/// The line of the InputError a config raises (0 when it raised none).
inline std::size_t error_line(const std::string& text, std::string* message = nullptr) {
  try {
    experiments::parse_sweep_config(text, "t.yaml");
  } catch (const datasets::InputError& e) {
    if (message) *message = e.what();
    return e.line();
  }
  return 0;
}
}  // namespace pdr::test
