#pragma once
// Integration steps from the recorded timestamps, for sensors whose samples are not evenly
// spaced (x-io NGIMU: 0 to 17.6 ms at a nominal 2.5 ms). The reference semantics integrate
// with a fixed step and never call this. Zero or negative steps and long gaps are handled by
// an explicit policy and counted in a report.
#include <cstddef>
#include <string>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

/// What to do with a step t_k - t_{k-1} <= 0 (a duplicated or out-of-order sample).
inline constexpr int kBadStepDrop =
    0;  ///< dt = 0: the sample is skipped; the next step counts from the last kept sample
inline constexpr int kBadStepNominal = 1;  ///< dt = nominal; the next step counts from t_k (a clock reset)
inline constexpr int kBadStepFail = 2;     ///< the run fails naming the sample
/// What to do with a step longer than gap_steps nominal steps.
inline constexpr int kGapIntegrate = 0;  ///< integrate over the measured step (reported)
inline constexpr int kGapNominal = 1;    ///< integrate over one nominal step
inline constexpr int kGapFail = 2;       ///< the run fails naming the sample

struct TimeStepSettings {
  bool use_timestamps = false;  ///< false: every step is the nominal dt (reference)
  int bad_step_policy = kBadStepDrop;
  double gap_steps = 4.0;  ///< a step longer than this many nominal steps is a gap
  int gap_policy = kGapIntegrate;
};
inline constexpr TimeStepSettings kDefaultTimeSteps{};

struct TimeGap {
  std::size_t sample = 0;  ///< index k of the sample ending the step
  double t_s = 0.0;        ///< its timestamp [s]
  double step_s = 0.0;     ///< t_k - t_{k-1} [s]
};

struct TimeStepReport {
  std::size_t steps = 0;           ///< n - 1
  std::size_t zero_steps = 0;      ///< t_k == t_{k-1}
  std::size_t negative_steps = 0;  ///< t_k < t_{k-1}
  std::size_t gaps = 0;            ///< steps above the gap threshold
  double gap_threshold_s = 0.0;
  double min_step_s = 0.0, max_step_s = 0.0;  ///< over positive steps
  double mean_rate_hz = 0.0;                  ///< (n - 1) / (t_last - t_first), 0 when undefined
  std::vector<TimeGap> longest_gaps;          ///< up to kMaxListedGaps, longest first
  std::string failure;                        ///< set under a *Fail policy; empty otherwise
};
inline constexpr std::size_t kMaxListedGaps = 5;

struct TimeSteps {
  std::vector<double> dt;  ///< dt[k]: step into sample k [s], dt[0] = 0; 0 = sample dropped
  TimeStepReport report;
};

/// Steps and report; with use_timestamps off every dt[k>0] is nominal_dt_s (the report still
/// describes the timestamps).
TimeSteps compute_time_steps(const ImuSeries& imu, double nominal_dt_s, const TimeStepSettings& s);

/// A duration as a whole number of samples at the nominal step, at least 1.
int samples_in(double seconds, double nominal_dt_s);

}  // namespace pdr::engine
