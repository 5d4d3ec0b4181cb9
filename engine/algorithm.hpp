#pragma once
// The one algorithm interface every entry of the registry implements.
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/parameter_info.hpp"
#include "engine/run_input.hpp"
#include "engine/types.hpp"

namespace pdr::engine {

/// What a run reports beside the trajectory.
struct RunDiagnostics {
  std::vector<std::uint8_t> stance;  ///< detector output per sample (1 = at rest)
  std::size_t stance_samples = 0;
  std::size_t updates = 0;      ///< measurement updates applied
  std::vector<Vec3> n_vel;      ///< velocity per sample, navigation frame [m/s] (IEZ filters)
  std::vector<Vec3> b_gyro;     ///< gyro-bias estimate per sample [rad/s]
  std::vector<Vec3> b_accel;    ///< accelerometer-bias estimate per sample [m/s^2]
  std::vector<double> P_trace;  ///< trace of the error covariance per sample
  /// Attitude per sample, body to navigation frame (n_v = C_nb[k] b_v), in the frame of n_pos; a
  /// smoother's is the smoothed one, XIO's its AHRS's.
  std::vector<Mat3> C_nb;
  std::string failure;  ///< empty when the run succeeded
};

struct RunResult {
  std::vector<Vec3> n_pos;  ///< position per sample, navigation frame [m], p_0 = 0
  RunDiagnostics diag;
  bool ok() const { return diag.failure.empty(); }
  /// The attitude at the last sample (identity for a run without attitudes).
  Mat3 C_nb_final() const { return diag.C_nb.empty() ? Mat3::Identity() : diag.C_nb.back(); }
};

/// The run contract: a successful run has a finite position (and velocity) per sample. A
/// smoother's backward pass can overflow where the forward pass stayed finite (a fuzz finding on
/// a damaged trial), so each smoother checks its own output with this; `pass` names it.
inline void fail_if_not_finite(RunResult& r, const char* pass) {
  if (!r.ok()) return;
  for (std::size_t k = 0; k < r.n_pos.size(); ++k) {
    const bool vel_bad = k < r.diag.n_vel.size() && !r.diag.n_vel[k].allFinite();
    // The attitude is not checked: a smoother turns it by the same smoothed error that moves the
    // position, and checking it cost 76 instructions per sample (docs/results/speed.md).
    if (!r.n_pos[k].allFinite() || vel_bad) {
      r.diag.failure = std::string("diverged: ") + pass + " is non-finite at sample " + std::to_string(k);
      return;
    }
  }
}

/// Design: `run` takes a RunInput, the IMU series plus what the recording stores
/// beside it (stance labels, truth positions for the VICON detector). RunInput converts
/// implicitly from an ImuSeries, so every caller's `a.run(imu)` is unchanged; an algorithm
/// written against the older `run(const ImuSeries& imu)` becomes `run(const RunInput& in)` and
/// reads `in.imu` (mechanical). Parameters stay numeric (set_parameter, SI) with two kinds
/// beside them: a choice among names (stance.detector) and a text naming something of the
/// recording (stance.labels), set through set_text_parameter; a number that may name a
/// recording value (stance.threshold=G_shoe_opt, ParameterInfo::from_recording) is resolved to
/// its number by the config layer before the run, so the engine only ever sees doubles.
class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::string id() const = 0;
  virtual std::string description() const = 0;
  virtual std::vector<ParameterInfo> parameters() const = 0;
  /// Sets one parameter by key in SI units; returns false when the key is unknown.
  virtual bool set_parameter(std::string_view key, double value_si) = 0;
  /// Sets a kChoice or kName parameter; false when the key is not one or the value is refused.
  virtual bool set_text_parameter(std::string_view key, std::string_view value) = 0;
  /// Runs over one recording. Data problems (too short, never at rest, divergence) come back
  /// as diag.failure, never as an exception or a crash.
  virtual RunResult run(const RunInput& in) const = 0;
  virtual std::unique_ptr<Algorithm> clone() const = 0;
  /// True when run() takes the step, timestamps and alignment window from RunInput::facts (a
  /// new algorithm need not declare dt, time.use_timestamps, alignment.seconds); the harness
  /// then counts a format's value of those keys as used, and otherwise names it as not applied.
  virtual bool reads_recording_facts() const { return false; }
};

/// Implements the parameter plumbing for an algorithm whose settings struct has a
/// `visit_parameters(Settings&, F)` overload calling F(ParameterInfo, field&) for each tunable
/// field: double, int or bool (numbers), or a type with parameter_text/parse_parameter_text
/// overloads (an enumeration, a ParameterText: engine/stance/stance.hpp); Derived only writes id,
/// description and run.
template <class Derived, class Settings>
class AlgorithmWith : public Algorithm {
 public:
  explicit AlgorithmWith(const Settings& s) : settings_(s) {}
  std::vector<ParameterInfo> parameters() const override {
    std::vector<ParameterInfo> out;
    Settings copy = settings_;
    visit_parameters(copy, [&](ParameterInfo info, auto& value) {
      using T = std::decay_t<decltype(value)>;
      if constexpr (std::is_arithmetic_v<T>)
        info.value_si = static_cast<double>(value);
      else
        info.text = parameter_text(value);
      out.push_back(std::move(info));
    });
    return out;
  }
  bool set_text_parameter(std::string_view key, std::string_view text) override {
    bool done = false;
    visit_parameters(settings_, [&](const ParameterInfo& info, auto& value) {
      using T = std::decay_t<decltype(value)>;
      if constexpr (!std::is_arithmetic_v<T>) {
        if (info.key == key) done = parse_parameter_text(text, value);
      }
    });
    return done;
  }
  bool set_parameter(std::string_view key, double value_si) override {
    bool found = false;
    visit_parameters(settings_, [&](const ParameterInfo& info, auto& value) {
      if (info.key == key) {
        using T = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<T, bool>)
          value = value_si != 0.0;
        else if constexpr (std::is_integral_v<T>)
          value = static_cast<T>(std::lround(value_si));
        else if constexpr (std::is_floating_point_v<T>)
          value = value_si;
        found = std::is_arithmetic_v<T>;
      }
    });
    return found;
  }
  std::unique_ptr<Algorithm> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
  const Settings& settings() const { return settings_; }

 protected:
  Settings settings_;
};

}  // namespace pdr::engine
