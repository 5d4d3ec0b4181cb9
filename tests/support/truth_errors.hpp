#pragma once
// Errors of a filtered and a smoothed trajectory against a simulated walk's truth, for the
// smoother tests of the IEZ filters and PYSHOE (tests/engine).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "datasets/sim/simulated_dataset.hpp"
#include "engine/algorithm.hpp"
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
                                                  const std::vector<Vec3>& truth,
                                                  const std::vector<std::uint8_t>& stance) {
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

/// A filter and its smoothed twin on simulated walks 1..walks of `req` (IMU 2): the mean errors
/// against the truth (filtered, smoothed), the worst speed at a stance sample of each, whether
/// every run succeeded and every smoothed run ends where its filter does.
struct SmootherComparison {
  std::array<TruthErrors, 2> mean{};
  double worst_stance_speed_filtered = 0.0, worst_stance_speed_smoothed = 0.0;  // m/s
  bool all_ok = true, same_end = true;

  /// The figures, for a test's INFO.
  std::string describe() const {
    std::ostringstream o;
    o << "mean horizontal RMS filtered " << mean[0].horizontal << " m, smoothed " << mean[1].horizontal
      << "; swing RMS " << mean[0].swing << ", " << mean[1].swing << "; stance |v| smoothed "
      << worst_stance_speed_smoothed << ", filtered " << worst_stance_speed_filtered << " m/s";
    return o.str();
  }
};
inline SmootherComparison compare_on_walks(const engine::Algorithm& filter, const engine::Algorithm& smoother,
                                           const datasets::sim::SimulationRequest& req, int walks) {
  SmootherComparison out;
  for (int i = 1; i <= walks; ++i) {
    const auto walk = datasets::sim::simulate_walk(req, i);
    const auto rec = datasets::sim::to_recording(walk, 2, req.config);
    const auto f = filter.run(rec.samples);
    const auto s = smoother.run(rec.samples);
    if (!f.ok() || !s.ok()) {
      out.all_ok = false;
      return out;
    }
    out.same_end = out.same_end && s.n_pos.back() == f.n_pos.back();  // the last smoothed state is the filtered one
    const auto e = errors_to_truth(f.n_pos, s.n_pos, walk.truth.n_pos, f.diag.stance);
    for (std::size_t j = 0; j < 2; ++j) {
      out.mean[j].horizontal += e[j].horizontal / walks;
      out.mean[j].swing += e[j].swing / walks;
    }
    for (std::size_t k = 1; k < s.n_pos.size(); ++k)
      if (s.diag.stance[k]) {
        out.worst_stance_speed_smoothed = std::max(out.worst_stance_speed_smoothed, s.diag.n_vel[k].norm());
        out.worst_stance_speed_filtered = std::max(out.worst_stance_speed_filtered, f.diag.n_vel[k].norm());
      }
  }
  return out;
}

}  // namespace pdr::test
