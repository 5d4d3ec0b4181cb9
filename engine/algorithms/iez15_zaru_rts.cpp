// 15IEZ+ZARU+RTS: 15IEZ+ZARU with the fixed-interval RTS smoother after the forward pass (offline).
#include "engine/filters/iez_filter.hpp"

namespace pdr::engine {
std::unique_ptr<Algorithm> make_15iez_zaru_rts() {
  IezSettings s = kDefaultIez;
  s.smoother_rts = true;
  return std::make_unique<IezAlgorithm>("15IEZ+ZARU+RTS", "15IEZ+ZARU, then RTS-smoothed over the whole walk (offline)",
                                        15, Orientation::kIntegration, s);
}
}  // namespace pdr::engine
