#pragma once
// The estimate against the recording's ground truth (datasets/ground_truth.hpp), as walk prints
// it under "ground_truth" and the sweep stores it per walk: named figures in metres, computed by
// the pure functions of engine/metrics/trajectory_metrics.hpp. Kinds and their figures:
//   trajectory:  ate_2d_m, ate_3d_m, h_err_mean_m (mean horizontal error after the same
//                alignment), max_dist_error_m (gaitmap's score), truth_samples; with truth per
//                sample also armse_2d_m, armse_3d_m (PyShoe's alignment and metric) and
//                h_err_start_aligned_m (mean horizontal error after that start alignment)
//   footsteps:   footstep_error_mean_m, footstep_error_rms_m, footstep_error_last_m,
//                strides_found, strides_matched, strides_expected
//   closed_loop: final_displacement_2d_m, final_displacement_3d_m
//   length:      EP, abs_ED (eqs. 30-31 with the dataset's own length)
// The estimate is compared in the truth's z-up frame; --trajectory output stays unaligned.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "datasets/recording.hpp"
#include "engine/algorithm.hpp"
#include "engine/metrics/pyshoe_metrics.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "engine/metrics/trajectory_metrics.hpp"

namespace pdr::experiments {

using TruthFigures = std::vector<std::pair<std::string, double>>;

/// For figures: the truth and the estimate in one frame (a trajectory: the estimate moved onto
/// the truth by the ATE alignment; footsteps: the truth's footsteps turned onto the estimate).
struct TruthPaths {
  std::vector<engine::Vec3> truth;
  std::vector<engine::Vec3> estimate;
};

/// The figures of `run` on `rec` for its kind of truth (empty for none), from the run's walk
/// metrics and PyShoe's score as score() (score.hpp, the one caller) computed them. `footsteps`
/// sets the stance-phase rules and the alignment stride of footstep truth; `paths`, when given,
/// receives what a figure draws.
TruthFigures truth_figures(const datasets::Recording& rec, const engine::RunResult& run,
                           const engine::WalkMetrics& walk, const std::optional<engine::PyshoeScore>& pyshoe,
                           const engine::FootstepSettings& footsteps, TruthPaths* paths);

/// The one figure the CI gate (`pdrbench check`) compares for a kind of truth, lower is better:
/// trajectory ate_2d_m (every trajectory truth has it, per sample or interpolated; RMS after the
/// rigid alignment of J. Sturm et al., "A Benchmark for the Evaluation of RGB-D SLAM Systems",
/// IROS 2012), footsteps footstep_error_mean_m (the gdin owners' score), closed_loop
/// final_displacement_3d_m (x-io's figure). nullopt for length and none: the gate compares EP
/// and abs(ED) there.
std::optional<std::string> gated_truth_figure(std::string_view truth_kind);

/// The two alignments of an estimate onto a trajectory truth the figures use: kAte, the
/// least-squares yaw and offset of ate_2d_m / ate_3d_m (truth interpolated to the estimate's
/// times); kPyshoe, PyShoe's start and heading alignment of armse_2d_m (docs/methods/pyshoe.md s6, per-sample
/// truth only).
enum class TruthAlignment { kAte, kPyshoe };

/// The estimate moved into the truth's own frame by that alignment, one row per sample, so it
/// lies on TrajectoryTruth::pos_m (a left-handed truth's mirror applied). Throws
/// std::invalid_argument naming what is missing: no trajectory truth, or kPyshoe without a
/// per-sample truth or with too few samples. `yaw_rad`, when given, receives the rotation about
/// z the alignment applied (an attitude in the truth's frame is R_z(yaw) C_nb), or nullopt for a
/// left-handed truth: through a mirror no rotation takes the body to the truth's frame.
std::vector<engine::Vec3> estimate_in_truth_frame(const datasets::Recording& rec, const engine::RunResult& run,
                                                  TruthAlignment how, std::optional<double>* yaw_rad = nullptr);

/// {"kind": ..., figure: value, ...}: what walk prints as "ground_truth", from the run's
/// truth figures (Score::truth, score.hpp).
nlohmann::json truth_report(const datasets::Recording& rec, const TruthFigures& figures);

}  // namespace pdr::experiments
