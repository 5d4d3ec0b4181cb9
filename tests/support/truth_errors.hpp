#pragma once
// Errors of a filtered and a smoothed trajectory against a simulated walk's truth, for the
// smoother tests of the IEZ filters and PYSHOE (tests/engine).
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace pdr::test {

using engine::Vec3;

/// Errors against the truth (shifted to start at 0), both trajectories turned about z by the
/// heading that best fits the *filtered* one (2D Procrustes), so both are judged in the filter's
/// frame: horizontal RMS position error, and RMS 3D error of the displacement since the last
/// stance sample (the swing's shape, what a footstep metric sees).
struct TruthErrors {
  double horizontal = 0.0, swing = 0.0;
};
inline std::array<TruthErrors, 2> errors_to_truth(const std::vector<Vec3>& filtered, const std::vector<Vec3>& smoothed,
                                                  const std::vector<Vec3>& truth, const std::vector<std::uint8_t>& stance) {
  double sxx = 0.0, sxy = 0.0;  // angle maximising sum truth . R p
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const Vec3 t = truth[k] - truth[0];
    sxx += filtered[k].x() * t.x() + filtered[k].y() * t.y();
    sxy += filtered[k].x() * t.y() - filtered[k].y() * t.x();
  }
  const double a = std::atan2(sxy, sxx), c = std::cos(a), s = std::sin(a);
  const auto errors = [&](const std::vector<Vec3>& p) {
    const auto turned = [&](const Vec3& v) { return Vec3(c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()); };
    double h = 0.0, sw = 0.0;
    std::size_t anchor = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      if (stance[k]) anchor = k;
      h += (turned(p[k]) - (truth[k] - truth[0])).head<2>().squaredNorm();
      sw += (turned(p[k] - p[anchor]) - (truth[k] - truth[anchor])).squaredNorm();
    }
    const auto n = static_cast<double>(truth.size());
    return TruthErrors{std::sqrt(h / n), std::sqrt(sw / n)};
  };
  return {errors(filtered), errors(smoothed)};
}

}  // namespace pdr::test
