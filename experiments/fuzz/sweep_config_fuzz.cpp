// libFuzzer target: the YAML sweep-configuration loader (experiments/config.hpp). Anything it
// accepts must build its algorithms; anything it refuses must be an InputError (file:line).
#include <cstdint>
#include <string>

#include "datasets/input_error.hpp"
#include "experiments/config.hpp"
#include "experiments/fuzz/fuzz_support.hpp"

using namespace pdr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto c = experiments::parse_sweep_config(text, "/nonexistent/pdr-fuzz/sweep.yaml");
    for (const auto& a : c.algorithms)
      if (!experiments::build_algorithm(a)) fuzz::finding("an accepted algorithm entry does not build");
  } catch (const datasets::InputError&) {}
  return 0;
}
