#include "engine/metrics/trajectory_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr::engine {

namespace {

Vec3 rotate_z(const Vec3& p, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z()};
}

}  // namespace

std::vector<Vec3> interpolate_positions(const std::vector<double>& t_truth, const std::vector<Vec3>& p_truth,
                                        const std::vector<double>& t_query) {
  if (t_truth.size() != p_truth.size() || t_truth.empty())
    throw std::invalid_argument("interpolate_positions: truth times and positions must be non-empty and of equal size");
  std::vector<Vec3> out;
  out.reserve(t_query.size());
  std::size_t j = 0;  // t_truth[j] <= t < t_truth[j + 1], advanced monotonically for sorted queries
  for (const double t : t_query) {
    if (t <= t_truth.front()) {
      out.push_back(p_truth.front());
      continue;
    }
    if (t >= t_truth.back()) {
      out.push_back(p_truth.back());
      continue;
    }
    if (t < t_truth[j]) j = 0;
    while (j + 1 < t_truth.size() && t_truth[j + 1] <= t) ++j;
    const double span = t_truth[j + 1] - t_truth[j];
    const double w = span > 0.0 ? (t - t_truth[j]) / span : 0.0;
    out.push_back((1.0 - w) * p_truth[j] + w * p_truth[j + 1]);
  }
  return out;
}

Vec3 YawAlignment::apply(const Vec3& p) const { return rotate_z(p, yaw_rad) + offset_m; }

YawAlignment fit_yaw_alignment(const std::vector<Vec3>& est, const std::vector<Vec3>& truth) {
  if (est.size() != truth.size() || est.empty())
    throw std::invalid_argument("fit_yaw_alignment: estimate and truth must be non-empty and of equal size");
  const double n = static_cast<double>(est.size());
  Vec3 me = Vec3::Zero(), mt = Vec3::Zero();
  for (std::size_t k = 0; k < est.size(); ++k) {
    me += est[k];
    mt += truth[k];
  }
  me /= n;
  mt /= n;
  // Umeyama (1991) eq. 40-41 in the plane: the rotation maximising sum t_k . R e_k of the
  // centred points has tan(yaw) = sum(e x t)_z / sum(e . t).
  double sc = 0.0, ss = 0.0;
  for (std::size_t k = 0; k < est.size(); ++k) {
    const Vec3 e = est[k] - me, t = truth[k] - mt;
    sc += e.x() * t.x() + e.y() * t.y();
    ss += e.x() * t.y() - e.y() * t.x();
  }
  YawAlignment a;
  a.yaw_rad = (sc == 0.0 && ss == 0.0) ? 0.0 : std::atan2(ss, sc);
  a.offset_m = mt - rotate_z(me, a.yaw_rad);
  return a;
}

AteResult absolute_trajectory_error(const std::vector<Vec3>& est, const std::vector<Vec3>& truth) {
  AteResult r;
  r.alignment = fit_yaw_alignment(est, truth);
  r.samples = est.size();
  double s2 = 0.0, s3 = 0.0, s1 = 0.0;
  for (std::size_t k = 0; k < est.size(); ++k) {
    const Vec3 d = r.alignment.apply(est[k]) - truth[k];
    const double h2 = d.x() * d.x() + d.y() * d.y();
    s2 += h2;
    s3 += h2 + d.z() * d.z();
    s1 += std::sqrt(h2);
  }
  const double n = static_cast<double>(est.size());
  r.ate_2d_m = std::sqrt(s2 / n);
  r.ate_3d_m = std::sqrt(s3 / n);
  r.mean_2d_m = s1 / n;
  return r;
}

double max_distance_from_start_error(const std::vector<Vec3>& est, const std::vector<Vec3>& truth) {
  const auto max_dist = [](const std::vector<Vec3>& p) {
    double m = 0.0;
    for (const auto& x : p) m = std::max(m, std::hypot(x.x() - p.front().x(), x.y() - p.front().y()));
    return m;
  };
  if (est.empty() || truth.empty()) throw std::invalid_argument("max_distance_from_start_error: empty trajectory");
  return std::abs(max_dist(est) - max_dist(truth));
}

std::vector<std::pair<std::size_t, std::size_t>> stance_phases(const std::vector<std::uint8_t>& stance,
                                                               const std::vector<double>& t_s,
                                                               const FootstepSettings& s) {
  if (stance.size() != t_s.size()) throw std::invalid_argument("stance_phases: stance and times differ in size");
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  for (std::size_t k = 0; k < stance.size(); ++k) {
    if (!stance[k]) continue;
    if (!runs.empty() && runs.back().second + 1 == k)
      runs.back().second = k;
    else
      runs.emplace_back(k, k);
  }
  std::vector<std::pair<std::size_t, std::size_t>> merged;
  for (const auto& r : runs) {
    if (!merged.empty() && t_s[r.first] - t_s[merged.back().second] < s.min_swing_s)
      merged.back().second = r.second;
    else
      merged.push_back(r);
  }
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const auto& r : merged)
    if (t_s[r.second] - t_s[r.first] >= s.min_stance_s || (out.empty() && r.first == 0)) out.push_back(r);
  return out;
}

namespace {

/// Footsteps of the estimate and of the truth, both from stride 0, the truth turned onto the
/// estimate's heading stride 0 -> align_stride (gdin README: the owners' rule).
struct MatchedSteps {
  std::vector<Vec3> est, truth;
  std::size_t found = 0, expected = 0;
};
MatchedSteps match_footsteps(const std::vector<Vec3>& est, const std::vector<std::uint8_t>& stance,
                             const std::vector<double>& t_s, const std::vector<Vec3>& truth_steps,
                             const FootstepSettings& s) {
  if (est.size() != stance.size()) throw std::invalid_argument("footstep_error: estimate and stance differ in size");
  if (truth_steps.empty()) throw std::invalid_argument("footstep_error: no truth footsteps");
  const auto phases = stance_phases(stance, t_s, s);
  MatchedSteps m;
  m.expected = truth_steps.size() - 1;  // stride 0 is the standing start
  m.found = phases.empty() ? 0 : phases.size() - 1;
  if (phases.empty()) return m;
  const std::size_t n = std::min(m.found, m.expected) + 1;
  for (std::size_t k = 0; k < n; ++k) {
    m.est.push_back(est[phases[k].second] - est[phases[0].second]);
    m.truth.push_back(truth_steps[k] - truth_steps[0]);
  }
  // Heading from stride 0 to the alignment stride (or the last one compared, on short walks).
  const std::size_t a = std::min(static_cast<std::size_t>(std::max(s.align_stride, 1)), n - 1);
  const double yaw = a == 0 ? 0.0 : std::atan2(m.est[a].y(), m.est[a].x()) - std::atan2(m.truth[a].y(), m.truth[a].x());
  for (auto& t : m.truth) t = rotate_z(t, yaw);
  return m;
}

}  // namespace

FootstepResult footstep_error(const std::vector<Vec3>& est, const std::vector<std::uint8_t>& stance,
                              const std::vector<double>& t_s, const std::vector<Vec3>& truth_steps,
                              const FootstepSettings& s) {
  const auto m = match_footsteps(est, stance, t_s, truth_steps, s);
  FootstepResult r;
  r.strides_expected = m.expected;
  r.strides_found = m.found;
  r.strides_matched = std::min(m.found, m.expected);
  if (m.est.empty()) return r;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 0; k < m.est.size(); ++k) {
    const Vec3 d = m.truth[k] - m.est[k];
    const double h = std::hypot(d.x(), d.y());
    sum += h;
    sum2 += h * h;
    r.last_m = h;
  }
  const double n = static_cast<double>(m.est.size());
  r.mean_m = sum / n;
  r.rms_m = std::sqrt(sum2 / n);
  return r;
}

std::vector<Vec3> aligned_footsteps(const std::vector<Vec3>& est, const std::vector<std::uint8_t>& stance,
                                    const std::vector<double>& t_s, const std::vector<Vec3>& truth_steps,
                                    const FootstepSettings& s) {
  auto m = match_footsteps(est, stance, t_s, truth_steps, s);
  const auto phases = stance_phases(stance, t_s, s);
  const Vec3 origin = phases.empty() ? Vec3::Zero() : est[phases[0].second];
  for (auto& t : m.truth) t += origin;
  return m.truth;
}

}  // namespace pdr::engine
