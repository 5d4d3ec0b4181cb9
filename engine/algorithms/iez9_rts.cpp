// 9IEZ+RTS: 9IEZ with the fixed-interval RTS smoother after the forward pass (offline).
#include "engine/filters/iez_filter.hpp"

namespace pdr::engine {
std::unique_ptr<Algorithm> make_9iez_rts() {
  IezSettings s = kDefaultIez;
  s.smoother_rts = true;
  return std::make_unique<IezAlgorithm>("9IEZ+RTS", "9IEZ, then RTS-smoothed over the whole walk (offline)", 9,
                                        Orientation::kIntegration, s);
}
}  // namespace pdr::engine
