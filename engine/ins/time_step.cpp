#include "engine/ins/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdr::engine {

TimeSteps compute_time_steps(const ImuSeries& imu, double nominal_dt_s, const TimeStepSettings& s) {
  TimeSteps out;
  auto& rep = out.report;
  const std::size_t n = imu.size();
  out.dt.assign(n, 0.0);
  if (s.use_timestamps && (s.bad_step_policy < kBadStepDrop || s.bad_step_policy > kBadStepFail ||
                           s.gap_policy < kGapIntegrate || s.gap_policy > kGapFail || !(s.gap_steps > 0.0))) {
    rep.failure = "timestamps: policies are codes 0..2 and time.gap_steps must be positive";
    return out;
  }
  if (n < 2) return out;
  rep.steps = n - 1;
  rep.gap_threshold_s = s.gap_steps * nominal_dt_s;
  rep.min_step_s = std::numeric_limits<double>::infinity();
  const double span = imu.back().t_s - imu.front().t_s;
  if (span > 0.0) rep.mean_rate_hz = static_cast<double>(n - 1) / span;

  std::vector<TimeGap> gaps;
  double t_prev = imu[0].t_s;  // timestamp the next step counts from
  for (std::size_t k = 1; k < n; ++k) {
    const double t = imu[k].t_s;
    const double step = t - t_prev;
    double dt = step;
    if (step <= 0.0) {
      ++(step == 0.0 ? rep.zero_steps : rep.negative_steps);
      if (s.bad_step_policy == kBadStepFail && s.use_timestamps && rep.failure.empty())
        rep.failure = "timestamps: step " + std::to_string(step) + " s into sample " + std::to_string(k) +
                      " is not positive (time.bad_step_policy = fail)";
      if (s.bad_step_policy == kBadStepNominal) {
        dt = nominal_dt_s;
        t_prev = t;
      } else {
        dt = 0.0;  // dropped: t_prev stays at the last kept sample
      }
    } else {
      rep.min_step_s = std::min(rep.min_step_s, step);
      rep.max_step_s = std::max(rep.max_step_s, step);
      if (step > rep.gap_threshold_s) {
        ++rep.gaps;
        gaps.push_back({k, t, step});
        if (s.gap_policy == kGapFail && s.use_timestamps && rep.failure.empty())
          rep.failure = "timestamps: gap of " + std::to_string(step) + " s before sample " + std::to_string(k) +
                        " (time.gap_policy = fail)";
        if (s.gap_policy == kGapNominal) dt = nominal_dt_s;
      }
      t_prev = t;
    }
    out.dt[k] = s.use_timestamps ? dt : nominal_dt_s;
  }
  if (!std::isfinite(rep.min_step_s)) rep.min_step_s = 0.0;
  const auto listed = std::min(gaps.size(), kMaxListedGaps);
  std::partial_sort(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(listed), gaps.end(),
                    [](const TimeGap& a, const TimeGap& b) { return a.step_s > b.step_s; });
  rep.longest_gaps.assign(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(listed));
  return out;
}

int samples_in(double seconds, double nominal_dt_s) {
  if (!(nominal_dt_s > 0.0)) return 1;
  return std::max(1, static_cast<int>(std::lround(seconds / nominal_dt_s)));
}

}  // namespace pdr::engine
