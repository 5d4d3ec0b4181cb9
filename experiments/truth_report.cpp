#include "experiments/truth_report.hpp"

#include <cmath>
#include <stdexcept>
#include <variant>

#include "engine/metrics/walk_metrics.hpp"
#include "experiments/pyshoe_truth.hpp"

namespace pdr::experiments {

namespace {

std::vector<double> times(const datasets::Recording& rec) {
  std::vector<double> t;
  t.reserve(rec.samples.size());
  for (const auto& s : rec.samples) t.push_back(s.t_s);
  return t;
}

/// The truth at the estimate's samples in a right-handed frame, and the ATE against it.
struct AteFit {
  std::vector<engine::Vec3> p_truth;
  engine::AteResult ate;
};
AteFit ate_fit(const datasets::TrajectoryTruth& truth, const datasets::Recording& rec, const engine::RunResult& run) {
  // Per-sample truth is used as it is; other truth is interpolated to the estimate's times.
  auto p_truth = truth.per_imu_sample && truth.pos_m.size() == run.n_pos.size()
                     ? truth.pos_m
                     : engine::interpolate_positions(truth.t_s, truth.pos_m, times(rec));
  if (truth.left_handed)  // PyShoe's VICON frame mirrors a right-handed z-up estimate (pyshoe-vicon README)
    for (auto& p : p_truth) p.y() = -p.y();
  auto ate = engine::absolute_trajectory_error(run.n_pos, p_truth);
  return {std::move(p_truth), ate};
}

TruthFigures trajectory_figures(const datasets::TrajectoryTruth& truth, const datasets::Recording& rec,
                                const engine::RunResult& run, TruthPaths* paths,
                                const std::optional<engine::PyshoeScore>& pyshoe) {
  const auto [p_truth, ate] = ate_fit(truth, rec, run);
  if (paths) {
    paths->estimate.clear();
    for (const auto& p : run.n_pos) paths->estimate.push_back(ate.alignment.apply(p));
    paths->truth = p_truth;
  }
  TruthFigures f{{"ate_2d_m", ate.ate_2d_m},
                 {"ate_3d_m", ate.ate_3d_m},
                 {"h_err_mean_m", ate.mean_2d_m},
                 {"max_dist_error_m", engine::max_distance_from_start_error(run.n_pos, p_truth)},
                 {"truth_samples", static_cast<double>(truth.pos_m.size())}};
  // PyShoe's own alignment and ARMSE (docs/methods/pyshoe.md s6-s7) where the truth is per sample; its 2D
  // figure divides the horizontal error by sqrt(2), so sqrt(2) ARMSE_2D is the mean horizontal
  // error after aligning the start and the heading at 0.8 m only.
  if (pyshoe) {
    f.emplace_back("armse_2d_m", pyshoe->armse_2d_m);
    f.emplace_back("armse_3d_m", pyshoe->armse_3d_m);
    f.emplace_back("h_err_start_aligned_m", std::sqrt(2.0) * pyshoe->armse_2d_m);
  }
  return f;
}

}  // namespace

TruthFigures truth_figures(const datasets::Recording& rec, const engine::RunResult& run, const engine::WalkMetrics& m,
                           const std::optional<engine::PyshoeScore>& pyshoe, const engine::FootstepSettings& footsteps,
                           TruthPaths* paths) {
  if (run.n_pos.empty()) return {};
  if (const auto* t = std::get_if<datasets::TrajectoryTruth>(&rec.truth))
    return trajectory_figures(*t, rec, run, paths, pyshoe);
  if (const auto* f = std::get_if<datasets::FootstepTruth>(&rec.truth)) {
    const auto r = engine::footstep_error(run.n_pos, run.diag.stance, times(rec), f->pos_m, footsteps);
    if (paths) {
      paths->estimate = run.n_pos;
      paths->truth = engine::aligned_footsteps(run.n_pos, run.diag.stance, times(rec), f->pos_m, footsteps);
    }
    return {{"footstep_error_mean_m", r.mean_m},
            {"footstep_error_rms_m", r.rms_m},
            {"footstep_error_last_m", r.last_m},
            {"strides_found", static_cast<double>(r.strides_found)},
            {"strides_matched", static_cast<double>(r.strides_matched)},
            {"strides_expected", static_cast<double>(r.strides_expected)}};
  }
  if (std::holds_alternative<datasets::ClosedLoopTruth>(rec.truth))
    return {{"final_displacement_2d_m", m.D_if}, {"final_displacement_3d_m", m.displacement_3d}};
  if (std::holds_alternative<datasets::LengthTruth>(rec.truth) && m.EP && m.ED)
    return {{"EP", *m.EP}, {"abs_ED", std::abs(*m.ED)}};
  return {};
}

std::vector<engine::Vec3> estimate_in_truth_frame(const datasets::Recording& rec, const engine::RunResult& run,
                                                  TruthAlignment how, std::optional<double>* yaw_rad) {
  const auto* truth = std::get_if<datasets::TrajectoryTruth>(&rec.truth);
  if (!truth) throw std::invalid_argument(rec.source + ": no trajectory truth to align the estimate with");
  if (run.n_pos.empty()) throw std::invalid_argument(rec.source + ": the run has no positions to align");
  std::vector<engine::Vec3> out;
  if (how == TruthAlignment::kAte) {
    const auto fit = ate_fit(*truth, rec, run);
    for (const auto& p : run.n_pos) out.push_back(fit.ate.alignment.apply(p));
    if (yaw_rad) *yaw_rad = truth->left_handed ? std::nullopt : std::optional(fit.ate.alignment.yaw_rad);
    if (truth->left_handed)  // fitted in the mirrored, right-handed frame: back into the truth's own
      for (auto& p : out) p.y() = -p.y();
    return out;
  }
  const auto a = pyshoe_truth_alignment(rec, run);
  if (!a)
    throw std::invalid_argument(rec.source + ": PyShoe's alignment needs a truth per IMU sample and more than " +
                                std::to_string(engine::kDefaultPyshoeAlign.fallback_index) + " samples");
  // x_al (already in the truth's frame, mirror included) is compared with gt_al = truth - truth[0]
  // (docs/methods/pyshoe.md s6): x_al + truth[0] lies on the truth
  if (yaw_rad) *yaw_rad = truth->left_handed ? std::nullopt : std::optional(a->angle_rad);
  for (const auto& p : a->estimate) out.push_back(p + truth->pos_m[0]);
  return out;
}

std::optional<std::string> gated_truth_figure(std::string_view truth_kind) {
  if (truth_kind == "trajectory") return "ate_2d_m";
  if (truth_kind == "footsteps") return "footstep_error_mean_m";
  if (truth_kind == "closed_loop") return "final_displacement_3d_m";
  return std::nullopt;
}

nlohmann::json truth_report(const datasets::Recording& rec, const TruthFigures& figures) {
  nlohmann::json j;
  j["kind"] = datasets::truth_kind(rec.truth);
  for (const auto& [k, v] : figures) {
    if (k == "truth_samples" || k.rfind("strides_", 0) == 0)
      j[k] = static_cast<long long>(std::llround(v));
    else
      j[k] = v;
  }
  if (const auto* l = std::get_if<datasets::LengthTruth>(&rec.truth)) {
    j["true_length_m"] = l->length_m;
    j["closed_loop"] = l->closed_loop;
  }
  return j;
}

}  // namespace pdr::experiments
