#pragma once
// Walk metrics, paper eqs. (30)-(31) (docs/metrics.md "EP and ED"): horizontal positions only.
#include <optional>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

struct WalkMetrics {
  Vec3 final_position = Vec3::Zero();  ///< p_{N-1} - p_0 [m]
  double D_if = 0.0;                   ///< horizontal start-to-end distance [m]
  double D_E = 0.0;                    ///< horizontal distance travelled, sum |p_k - p_{k-1}| [m]
  std::optional<double> EP;            ///< D_if / D_T, eq. (30); none without D_T
  std::optional<double> ED;            ///< (D_T - D_E) / D_T, eq. (31), signed; none without D_T
  double displacement_3d = 0.0;        ///< |p_{N-1} - p_0| in 3D [m]
};

/// `true_length_m` D_T; without it, no EP or ED (never a default course).
WalkMetrics compute_metrics(const std::vector<Vec3>& n_pos, std::optional<double> true_length_m);

}  // namespace pdr::engine
