// 15IEZ+ZARU+MAD (Table I): 15-state EKF, ZUPT+ZARU, Madgwick orientation on bias-corrected rates.
#include "engine/filters/iez_filter.hpp"

namespace pdr::engine {
std::unique_ptr<Algorithm> make_15iez_zaru_mad() {
  return std::make_unique<IezAlgorithm>(
      "15IEZ+ZARU+MAD", "15-state EKF (biases) with ZUPT and ZARU, Madgwick orientation", 15, Orientation::kMadgwick);
}
}  // namespace pdr::engine
