// 9IEZ (Table I): 9-state EKF, ZUPT, orientation by eq. (5). Reference-exact (docs/methods/iez-filters.md s5).
#include "engine/filters/iez_filter.hpp"

namespace pdr::engine {
std::unique_ptr<Algorithm> make_9iez() {
  return std::make_unique<IezAlgorithm>("9IEZ", "9-state EKF with ZUPT, orientation by eq. (5)", 9,
                                        Orientation::kIntegration);
}
}  // namespace pdr::engine
