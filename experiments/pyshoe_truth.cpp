#include "experiments/pyshoe_truth.hpp"

namespace pdr::experiments {

namespace {
/// The estimate as PyShoe's metric compares it with a per-sample truth; nullopt without one.
std::optional<std::vector<engine::Vec3>> comparable_estimate(const datasets::Recording& rec,
                                                             const engine::RunResult& run) {
  const auto* t = std::get_if<datasets::TrajectoryTruth>(&rec.truth);
  if (!t || !t->per_imu_sample || t->pos_m.size() != run.n_pos.size()) return std::nullopt;
  if (run.n_pos.size() <= engine::kDefaultPyshoeAlign.fallback_index) return std::nullopt;
  std::vector<engine::Vec3> est = run.n_pos;
  if (t->left_handed)
    for (auto& p : est) p.y() = -p.y();
  return est;
}
}  // namespace

std::optional<engine::PyshoeScore> pyshoe_truth_score(const datasets::Recording& rec, const engine::RunResult& run) {
  const auto est = comparable_estimate(rec, run);
  if (!est) return std::nullopt;
  return engine::pyshoe_score(*est, std::get<datasets::TrajectoryTruth>(rec.truth).pos_m);
}

std::optional<engine::PyshoeAlignment> pyshoe_truth_alignment(const datasets::Recording& rec,
                                                              const engine::RunResult& run) {
  const auto est = comparable_estimate(rec, run);
  if (!est) return std::nullopt;
  return engine::pyshoe_align(*est, std::get<datasets::TrajectoryTruth>(rec.truth).pos_m);
}

std::string detector_of(const engine::Algorithm& a) {
  std::string detector, labels;
  for (const auto& p : a.parameters()) {
    if (p.key == "stance.detector") detector = p.text;
    if (p.key == "stance.labels") labels = p.text;
  }
  return detector == "labels" ? "labels:" + labels : detector;
}

std::optional<double> stored_figure(const datasets::Recording& rec, const std::string& detector) {
  std::string d = detector;
  if (d.rfind("labels:zv_", 0) == 0 && d.size() > 14 && d.compare(d.size() - 4, 4, "_opt") == 0)
    d = d.substr(10, d.size() - 14);  // labels:zv_<d>_opt
  const auto it = rec.scalars.find("trial_error_" + d);
  if (it == rec.scalars.end()) return std::nullopt;
  return it->second;
}

}  // namespace pdr::experiments
