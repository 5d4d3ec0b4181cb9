// PYSHOE: PyShoe's ZUPT-aided error-state EKF (Wagstaff, Peretroukhin and Kelly, "Robust
// Data-Driven Zero-Velocity Detection for Foot-Mounted Inertial Navigation"; utiasSTARS/pyshoe
// INS.baseline), exactly as its code runs: docs/methods/pyshoe.md s3-s4, every "keep" kept. Output in the
// engine's right-handed z-up n frame: PyShoe's z-down (x, y, z) becomes (x, -y, -z).
#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <utility>

#include "engine/algorithm.hpp"
#include "engine/filters/pyshoe_ins.hpp"
#include "engine/stance/stance.hpp"

namespace pdr::engine {

namespace {

constexpr StanceSettings pyshoe_stance() {
  StanceSettings s;
  s.detector = StanceDetectorKind::kShoe;  // PyShoe's default detector
  return s;
}

}  // namespace

struct PyshoeSettings {
  StanceSettings stance = pyshoe_stance();
  PyshoeInsSettings ins = kDefaultPyshoeIns;
};
inline constexpr PyshoeSettings kDefaultPyshoe{};

template <class F>
void visit_parameters(PyshoeSettings& s, F&& f) {
  visit_parameters(s.stance, f);
  f(ParameterInfo{"dt", "s", 1.0, "fixed step T (PyShoe ignores the timestamps)"}, s.ins.dt);
  f(ParameterInfo{"gravity", "m/s^2", 1.0, "g added on the z-down axis"}, s.ins.gravity);
  f(ParameterInfo{"ekf.sigma_accel", "m/s^2", 1.0, "accelerometer noise of Q"}, s.ins.sigma_accel);
  f(ParameterInfo{"ekf.sigma_gyro", "rad/s", 1.0, "gyro noise of Q (PyShoe: 0.5 deg/s)"}, s.ins.sigma_gyro);
  f(ParameterInfo{"ekf.sigma_zupt", "m/s", 1.0, "ZUPT velocity noise"}, s.ins.sigma_zupt);
  f(ParameterInfo{"init.samples", "samples", 1.0, "leading samples whose mean accelerometer gives roll and pitch"},
    s.ins.init_samples);
  f(ParameterInfo{"smoother.rts", "bool", 1.0, "RTS-smooth the whole walk after the forward filter (offline)"},
    s.ins.smoother_rts);
}

class PyshoeAlgorithm : public AlgorithmWith<PyshoeAlgorithm, PyshoeSettings> {
 public:
  PyshoeAlgorithm(std::string id, std::string description, const PyshoeSettings& s = kDefaultPyshoe)
      : AlgorithmWith(s), id_(std::move(id)), description_(std::move(description)) {}
  std::string id() const override { return id_; }
  std::string description() const override { return description_; }
  RunResult run(const RunInput& in) const override {
    RunResult out;
    auto detected = detect(settings_.stance, in, settings_.ins.dt);
    if (!detected.failure.empty()) {
      out.diag.failure = detected.failure;
      return out;
    }
    out = run_pyshoe_ins(in.imu, detected.stance, settings_.ins);
    out.diag.stance = std::move(detected.stance);
    for (auto st : out.diag.stance) out.diag.stance_samples += st;
    return out;
  }

 private:
  std::string id_, description_;
};

std::unique_ptr<Algorithm> make_pyshoe() {
  return std::make_unique<PyshoeAlgorithm>(
      "PYSHOE", "PyShoe's ZUPT error-state EKF (9 states, quaternion), exactly as its code runs");
}

// PYSHOE+RTS: the same filter, then RTS-smoothed over the whole walk (offline). Beside PYSHOE
// because it is PYSHOE's registry class with one setting changed.
std::unique_ptr<Algorithm> make_pyshoe_rts() {
  PyshoeSettings s = kDefaultPyshoe;
  s.ins.smoother_rts = true;
  return std::make_unique<PyshoeAlgorithm>("PYSHOE+RTS", "PYSHOE, then RTS-smoothed over the whole walk (offline)", s);
}

}  // namespace pdr::engine
