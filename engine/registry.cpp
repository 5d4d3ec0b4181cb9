#include "engine/registry.hpp"

#include <array>

namespace pdr::engine {

// Each algorithm lives in its own file under engine/algorithms/ and defines its factory.
// To add one: write the file, then add one line `X(make_my_filter) \` above the end marker
// (every line ends in a backslash, so the line before is never edited; docs/adding-an-algorithm.md).
#define PDR_ALGORITHMS(X) \
  X(make_9iez)            \
  X(make_9iez_mad)        \
  X(make_15iez_zaru)      \
  X(make_15iez_zaru_mad)  \
  X(make_zvr)             \
  X(make_xio)             \
  X(make_9iez_rts)        \
  X(make_15iez_zaru_rts)  \
  X(make_pyshoe)          \
  X(make_pyshoe_rts)      \
  X(make_gaitmap)         \
  /* end of the list */

#define PDR_DECLARE(name) std::unique_ptr<Algorithm> name();
PDR_ALGORITHMS(PDR_DECLARE)
#undef PDR_DECLARE

namespace {
#define PDR_ENTRY(name) &name,
constexpr std::array kFactories{PDR_ALGORITHMS(PDR_ENTRY)};
#undef PDR_ENTRY
}  // namespace

std::span<const AlgorithmFactory> algorithm_factories() { return kFactories; }

std::unique_ptr<Algorithm> make_algorithm(std::string_view id) {
  for (auto make : kFactories) {
    auto a = make();
    if (a->id() == id) return a;
  }
  return nullptr;
}

}  // namespace pdr::engine
