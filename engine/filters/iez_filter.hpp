#pragma once
// The IEZ family of the paper (Table I): strapdown INS + error-state EKF + zero-velocity
// updates, with 9 or 15 error states and eq. (5) or Madgwick orientation. The four registered
// algorithms are this filter with different layouts and settings.
#include "engine/algorithm.hpp"
#include "engine/ins/alignment.hpp"
#include "engine/fault_injection.hpp"
#include "engine/ins/madgwick.hpp"
#include "engine/ins/mpu6050.hpp"
#include "engine/stance/stance.hpp"
#include "engine/ins/time_step.hpp"

namespace pdr::engine {

enum class Orientation { kIntegration, kMadgwick };  ///< eq. (5) or eq. (26)

struct IezSettings {
  AlignmentSettings alignment = kDefaultAlignment;
  StanceSettings stance = kDefaultStance;  ///< the detector component (engine/stance/stance.hpp)
  double dt = 0.01;  ///< fixed integration step [s] (reference semantics); the nominal step with time.use_timestamps
  TimeStepSettings time = kDefaultTimeSteps;  ///< integrate with the recorded timestamps (time_step.hpp)
  double alignment_seconds = 0.0;  ///< alignment length [s] when > 0, replaces alignment.samples at the nominal rate
  double gravity = kReferenceGravity;  ///< [m/s^2]
  double sigma_gyro = 0.01;            ///< attitude process noise, Q = (sigma dt)^2 [rad/s]
  double sigma_accel = 0.1;            ///< velocity process noise, Q = (sigma dt)^2 [m/s^2]
  double sigma_zupt = 0.01;            ///< ZUPT measurement noise [m/s]
  // 15-state only (docs/methods/iez-filters.md s6; values chosen on the real walks, see
  // configs/algorithms.yaml).
  double sigma_zaru = 0.1;                                  ///< ZARU measurement noise [rad/s]
  double sigma_gyro_bias_rw = 1e-6;                         ///< gyro-bias random walk [rad/s/sqrt(s)]
  double sigma_accel_bias_rw = 0.1e-3 * kReferenceGravity;  ///< accel-bias random walk [m/s^2/sqrt(s)] (0.1 mg/sqrt(s))
  double prior_gyro_bias = 1e-4;                            ///< gyro-bias prior sd [rad/s]
  double prior_accel_bias =
      20e-3 * kReferenceGravity;  ///< accel-bias prior sd [m/s^2] (20 mg: datasheet +-50..80 mg as 3 sigma)
  MadgwickSettings madgwick = kDefaultMadgwick;
  bool smoother_rts = false;  ///< offline: fixed-interval RTS smoothing after the forward pass (rts_smoother.hpp)
  bool floor_level = false;   ///< level floor: at every stance the height equals the first stance's (measurements.hpp)
  double floor_sigma = 0.01;  ///< level-floor noise [m] (a centimetre of foot-flat height repeatability; not tuned)
  FaultSettings fault = kNoFaults;  ///< injected faults for testing the CI gate (fault_injection.hpp); none by default
};
inline constexpr IezSettings kDefaultIez{};

/// Lists every tunable field of IezSettings with its config unit and SI factor.
template <class F>
void visit_parameters(IezSettings& s, F&& f) {
  constexpr double mg = kReferenceGravity * 1e-3;
  f(ParameterInfo{"alignment.samples", "samples", 1.0, "leading samples at rest used for alignment"},
    s.alignment.samples);
  f(ParameterInfo{"alignment.gyro_bias_from_rest", "bool", 1.0, "initial gyro bias = mean rate at rest"},
    s.alignment.gyro_bias_from_rest);
  visit_parameters(s.stance, f);
  f(ParameterInfo{"dt", "s", 1.0, "fixed integration step (nominal step with time.use_timestamps)"}, s.dt);
  f(ParameterInfo{"alignment.seconds", "s", 1.0, "alignment length when > 0 (replaces alignment.samples)"},
    s.alignment_seconds);
  f(ParameterInfo{"time.use_timestamps", "bool", 1.0, "integrate over the recorded steps instead of dt"},
    s.time.use_timestamps);
  f(ParameterInfo{"time.bad_step_policy", "code", 1.0, "step <= 0: 0 drop sample, 1 nominal dt, 2 fail"},
    s.time.bad_step_policy);
  f(ParameterInfo{"time.gap_steps", "steps", 1.0, "a step longer than this many nominal steps is a gap"},
    s.time.gap_steps);
  f(ParameterInfo{"time.gap_policy", "code", 1.0, "gap: 0 integrate measured step, 1 nominal dt, 2 fail"},
    s.time.gap_policy);
  f(ParameterInfo{"gravity", "m/s^2", 1.0, "gravity removed in the navigation frame"}, s.gravity);
  f(ParameterInfo{"ekf.sigma_gyro", "rad/s", 1.0, "attitude process noise"}, s.sigma_gyro);
  f(ParameterInfo{"ekf.sigma_accel", "m/s^2", 1.0, "velocity process noise"}, s.sigma_accel);
  f(ParameterInfo{"ekf.sigma_zupt", "m/s", 1.0, "ZUPT measurement noise"}, s.sigma_zupt);
  f(ParameterInfo{"ekf.sigma_zaru", "rad/s", 1.0, "ZARU measurement noise (15 states)"}, s.sigma_zaru);
  f(ParameterInfo{"ekf.sigma_gyro_bias_rw", "rad/s/sqrt(s)", 1.0, "gyro-bias random walk (15 states)"},
    s.sigma_gyro_bias_rw);
  f(ParameterInfo{"ekf.sigma_accel_bias_rw", "mg/sqrt(s)", mg, "accel-bias random walk (15 states)"},
    s.sigma_accel_bias_rw);
  f(ParameterInfo{"ekf.prior_gyro_bias", "rad/s", 1.0, "gyro-bias prior sd (15 states)"}, s.prior_gyro_bias);
  f(ParameterInfo{"ekf.prior_accel_bias", "mg", mg, "accel-bias prior sd (15 states)"}, s.prior_accel_bias);
  f(ParameterInfo{"madgwick.beta", "rad/s", 1.0, "Madgwick gradient gain"}, s.madgwick.beta);
  f(ParameterInfo{"madgwick.feedback", "bool", 1.0, "feed EKF attitude corrections into Madgwick"},
    s.madgwick.feedback);
  f(ParameterInfo{"smoother.rts", "bool", 1.0, "RTS-smooth the whole walk after the forward filter (offline)"},
    s.smoother_rts);
  f(ParameterInfo{"floor.level", "bool", 1.0, "level floor: stance height = first stance height (flat floors only)"},
    s.floor_level);
  f(ParameterInfo{"floor.sigma", "m", 1.0, "level-floor measurement noise"}, s.floor_sigma);
  visit_parameters(s.fault, f);
}

/// Runs the filter with the 9-state (ZUPT) or 15-state (ZUPT+ZARU) layout.
RunResult run_iez(const RunInput& in, const IezSettings& s, int states, Orientation orientation);

/// One IEZ variant as a registry entry.
class IezAlgorithm : public AlgorithmWith<IezAlgorithm, IezSettings> {
 public:
  IezAlgorithm(std::string id, std::string description, int states, Orientation orientation,
               const IezSettings& s = kDefaultIez)
      : AlgorithmWith(s),
        id_(std::move(id)),
        description_(std::move(description)),
        states_(states),
        orientation_(orientation) {}
  std::string id() const override { return id_; }
  std::string description() const override { return description_; }
  RunResult run(const RunInput& in) const override { return run_iez(in, settings_, states_, orientation_); }

 private:
  std::string id_, description_;
  int states_;
  Orientation orientation_;
};

}  // namespace pdr::engine
