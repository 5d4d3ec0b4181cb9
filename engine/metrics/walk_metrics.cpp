#include "engine/metrics/walk_metrics.hpp"

#include <cmath>

namespace pdr::engine {

WalkMetrics compute_metrics(const std::vector<Vec3>& n_pos, std::optional<double> true_length_m) {
  WalkMetrics m;
  if (n_pos.empty()) return m;
  for (std::size_t k = 1; k < n_pos.size(); ++k)
    m.D_E += std::hypot(n_pos[k].x() - n_pos[k - 1].x(), n_pos[k].y() - n_pos[k - 1].y());
  m.final_position = n_pos.back() - n_pos.front();
  m.D_if = std::hypot(m.final_position.x(), m.final_position.y());
  m.displacement_3d = m.final_position.norm();
  if (!true_length_m) return m;
  m.EP = m.D_if / *true_length_m;
  m.ED = (*true_length_m - m.D_E) / *true_length_m;
  return m;
}

}  // namespace pdr::engine
