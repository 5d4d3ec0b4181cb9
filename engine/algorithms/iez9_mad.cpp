// 9IEZ+MAD (Table I): 9-state EKF, ZUPT, Madgwick orientation (eq. 26, docs/methods/madgwick.md s2).
#include "engine/filters/iez_filter.hpp"

namespace pdr::engine {
std::unique_ptr<Algorithm> make_9iez_mad() {
  return std::make_unique<IezAlgorithm>("9IEZ+MAD", "9-state EKF with ZUPT, Madgwick orientation (eq. 26)", 9,
                                        Orientation::kMadgwick);
}
}  // namespace pdr::engine
