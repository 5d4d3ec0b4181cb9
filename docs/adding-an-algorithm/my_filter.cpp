// engine/algorithms/my_filter.cpp: the template of docs/adding-an-algorithm.md. It compiles as it
// stands and passes the shared battery (test_algorithm_template builds it with that battery).
// Copy it to engine/algorithms/, rename MY, MySettings and make_my_filter, and add one line
// `X(make_my_filter) \` to the list in engine/registry.cpp.
#include <string>
#include <utility>

#include "engine/algorithm.hpp"
#include "engine/ins/alignment.hpp"
#include "engine/ins/mpu6050.hpp"
#include "engine/stance/stance.hpp"
#include "engine/ins/strapdown.hpp"
#include "engine/ins/time_step.hpp"

namespace pdr::engine {

/// SI inside the engine; a config gives field units and the loader converts (ParameterInfo).
/// The step, the timestamps choice and the alignment length are not settings: they are facts of
/// the recording, which the harness hands to every run (RunInput::facts).
struct MySettings {
  AlignmentSettings alignment = kDefaultAlignment;  ///< the leading rest the attitude is levelled on
  StanceSettings stance = kDefaultStance;           ///< any of the shared detectors
  double gravity = kReferenceGravity;               ///< [m/s^2]
};
inline constexpr MySettings kDefaultMy{};
inline constexpr double kMyDefaultStep_s = 0.01;  ///< when the recording states no step (100 Hz)

template <class F>
void visit_parameters(MySettings& s, F&& f) {
  f(ParameterInfo{"alignment.samples", "samples", 1.0, "leading samples at rest used for alignment"},
    s.alignment.samples);
  visit_parameters(s.stance, f);  // stance.detector, stance.threshold, stance.window_s, ...
  f(ParameterInfo{"gravity", "m/s^2", 1.0, "gravity removed in the navigation frame"}, s.gravity);
}

class MyFilter : public AlgorithmWith<MyFilter, MySettings> {
 public:
  MyFilter() : AlgorithmWith(kDefaultMy) {}
  std::string id() const override { return "MY"; }
  std::string description() const override { return "template: strapdown INS, zero velocity at stance"; }
  bool reads_recording_facts() const override { return true; }  // step, timestamps, alignment: in.facts

  RunResult run(const RunInput& in) const override {
    const ImuSeries& imu = in.imu;
    RunResult out;  // data problems go to out.diag.failure, never an exception
    // The recording's facts (its format states them): nominal step, timestamps, alignment length.
    const double dt_s = in.facts.nominal_dt_s.value_or(kMyDefaultStep_s);
    TimeStepSettings time = kDefaultTimeSteps;
    time.use_timestamps = in.facts.use_timestamps.value_or(time.use_timestamps);
    AlignmentSettings alignment = settings_.alignment;
    if (in.facts.alignment_seconds) alignment.samples = samples_in(*in.facts.alignment_seconds, dt_s);
    if (alignment.samples < 1 || imu.size() <= static_cast<std::size_t>(alignment.samples)) {
      out.diag.failure = "too few samples for an alignment of " + std::to_string(alignment.samples) + " samples";
      return out;
    }
    // dt[k] is the step into sample k: the nominal dt, or the recorded one (0: sample dropped).
    const TimeSteps steps = compute_time_steps(imu, dt_s, time);
    if (!steps.report.failure.empty()) {
      out.diag.failure = steps.report.failure;
      return out;
    }
    // stance[k] = 1 at rest; statistic[k] and threshold for the PyShoe detectors (empty for paper).
    StanceOutcome stance = detect(settings_.stance, in, dt_s);
    if (!stance.failure.empty()) {
      out.diag.failure = stance.failure;
      return out;
    }
    out.diag.stance = std::move(stance.stance);
    for (auto at_rest : out.diag.stance) out.diag.stance_samples += at_rest;
    const Alignment level = align_static(imu, alignment);  // C_nb at sample 0 and the gyro bias
    NavState nav;
    nav.C_nb = level.C_nb;
    nav.n_f = level.C_nb * imu[0].b_f;
    out.n_pos.assign(imu.size(), Vec3::Zero());  // p_0 = 0, navigation frame (x, y level, z up)
    out.diag.C_nb.assign(imu.size(), nav.C_nb);  // the attitude per sample, body to navigation
    for (std::size_t k = 1; k < imu.size(); ++k) {
      const Vec3 n_pos_before = nav.n_pos;
      if (const double dt = steps.dt[k]; dt > 0.0) {
        const Mat3 C_nb = rotation_update(nav.C_nb, imu[k].b_omega - level.b_gyro, dt);  // eq. (5)
        integrate_step(nav, C_nb, imu[k].b_f, dt, settings_.gravity);                    // eqs. (6)-(8)
      }
      // The measurement: at rest the foot does not move. A filter would form the ZUPT residual
      // here (zupt_selection, engine/filters/measurements.hpp) and feed dx back with the error-state
      // signs of engine/filters/error_state.hpp; this template takes the measurement as exact.
      if (out.diag.stance[k]) {
        nav.n_vel.setZero();
        nav.n_pos = n_pos_before;
        ++out.diag.updates;
      }
      if (!nav.n_pos.allFinite() || !nav.n_vel.allFinite()) {
        out.diag.failure = "diverged: non-finite state at sample " + std::to_string(k);
        out.n_pos.resize(k);
        return out;
      }
      out.n_pos[k] = nav.n_pos;
      out.diag.C_nb[k] = nav.C_nb;
    }
    if (out.diag.updates == 0) out.diag.failure = "the detector never found the foot at rest";
    return out;
  }
};

std::unique_ptr<Algorithm> make_my_filter() { return std::make_unique<MyFilter>(); }

}  // namespace pdr::engine
