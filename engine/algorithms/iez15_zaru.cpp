// 15IEZ+ZARU (Table I): 15-state EKF with gyro and accel biases, ZUPT+ZARU (eq. 29), eq. (5).
#include "engine/filters/iez_filter.hpp"

namespace pdr::engine {
std::unique_ptr<Algorithm> make_15iez_zaru() {
  return std::make_unique<IezAlgorithm>(
      "15IEZ+ZARU", "15-state EKF (biases) with ZUPT and ZARU, orientation by eq. (5)", 15, Orientation::kIntegration);
}
}  // namespace pdr::engine
