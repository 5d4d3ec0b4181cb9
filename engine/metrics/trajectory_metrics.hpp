#pragma once
// Errors of an estimated trajectory against other labs' ground truth (docs/metrics.md): ATE after the
// least-squares rotation about z and translation, the distance-from-start error gaitmap scores,
// and the footstep error of the gdin dataset. Pure: plain vectors in, numbers out. The
// navigation frame is z up; the caller brings the truth into a right-handed z-up frame first.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

/// Truth positions at the query times: linear interpolation between truth samples, held at the
/// first/last sample outside the truth's span. t_truth must be non-decreasing.
std::vector<Vec3> interpolate_positions(const std::vector<double>& t_truth, const std::vector<Vec3>& p_truth,
                                        const std::vector<double>& t_query);

/// The rigid motion about the vertical that best maps the estimate onto the truth:
/// truth ~ R_z(yaw) est + offset, least squares over the horizontal positions (the closed form
/// of Umeyama 1991 restricted to a rotation about z, no scale; z only shifts by the mean).
struct YawAlignment {
  double yaw_rad = 0.0;
  Vec3 offset_m = Vec3::Zero();
  Vec3 apply(const Vec3& p) const;
};
YawAlignment fit_yaw_alignment(const std::vector<Vec3>& est, const std::vector<Vec3>& truth);

/// Absolute trajectory error: RMS of the position error after fit_yaw_alignment, horizontal
/// (2D) and full (3D), with the mean horizontal error as a third figure. Sizes must match.
struct AteResult {
  double ate_2d_m = 0.0;
  double ate_3d_m = 0.0;
  double mean_2d_m = 0.0;
  std::size_t samples = 0;
  YawAlignment alignment;
};
AteResult absolute_trajectory_error(const std::vector<Vec3>& est, const std::vector<Vec3>& truth);

/// |max horizontal distance from the start of the estimate - the same of the truth| [m]: the
/// score of gaitmap's zupt_dependency example (gaitmap README), needing no alignment.
double max_distance_from_start_error(const std::vector<Vec3>& est, const std::vector<Vec3>& truth);

/// Stance phases as the gdin owners count them (gdin README, "The owners' published results"):
/// maximal runs of stance samples, runs shorter than `min_stance_s` dropped, runs separated by a
/// swing shorter than `min_swing_s` merged; phase 0 is the standing start.
struct FootstepSettings {
  double min_stance_s = 0.05;  ///< [s] shorter stance runs are detector flicker
  double min_swing_s = 0.2;    ///< [s] a real swing lasts 0.3-0.5 s at 1.3 m strides
  int align_stride = 3;        ///< heading aligned on the direction stride 0 -> this stride
};
inline constexpr FootstepSettings kDefaultFootstep{};

/// [first, last] sample of each stance phase.
std::vector<std::pair<std::size_t, std::size_t>> stance_phases(const std::vector<std::uint8_t>& stance,
                                                               const std::vector<double>& t_s,
                                                               const FootstepSettings& s = kDefaultFootstep);

/// Footstep k of the estimate = its position at the last sample of stance phase k; footstep k
/// is compared with truth stride k (counted from the start, no time synchronisation). Both are
/// translated so that stride 0 lies at the origin and the truth is rotated about it so that its
/// direction stride 0 -> align_stride matches the estimate's; the error of a stride is the
/// horizontal distance. Only the first min(found, expected) strides are compared.
struct FootstepResult {
  double mean_m = 0.0;
  double rms_m = 0.0;
  double last_m = 0.0;            ///< error of the last stride compared
  std::size_t strides_found = 0;  ///< stance phases of the estimate
  std::size_t strides_expected = 0;
  std::size_t strides_matched = 0;
  bool all_matched() const { return strides_found == strides_expected; }
};
FootstepResult footstep_error(const std::vector<Vec3>& est, const std::vector<std::uint8_t>& stance,
                              const std::vector<double>& t_s, const std::vector<Vec3>& truth_steps,
                              const FootstepSettings& s = kDefaultFootstep);

/// The truth footsteps as footstep_error compares them, in the estimate's frame (for figures).
std::vector<Vec3> aligned_footsteps(const std::vector<Vec3>& est, const std::vector<std::uint8_t>& stance,
                                    const std::vector<double>& t_s, const std::vector<Vec3>& truth_steps,
                                    const FootstepSettings& s = kDefaultFootstep);

}  // namespace pdr::engine
