// ZVR: strapdown INS whose velocity is simply reset to zero at every stance sample - the
// baseline that every ZUPT-aided filter must beat, and the worked example of
// docs/adding-an-algorithm.md: one file like this plus one line in engine/registry.cpp.
#include <string>

#include "engine/ins/alignment.hpp"
#include "engine/algorithm.hpp"
#include "engine/ins/mpu6050.hpp"
#include "engine/stance/stance.hpp"
#include "engine/ins/strapdown.hpp"

namespace pdr::engine {

struct ZvrSettings {
  AlignmentSettings alignment = kDefaultAlignment;
  StanceSettings stance = kDefaultStance;
  double dt = 0.01;                    ///< integration step [s]
  double gravity = kReferenceGravity;  ///< [m/s^2]
};
inline constexpr ZvrSettings kDefaultZvr{};

template <class F>
void visit_parameters(ZvrSettings& s, F&& f) {
  f(ParameterInfo{"alignment.samples", "samples", 1.0, "leading samples at rest used for alignment"},
    s.alignment.samples);
  visit_parameters(s.stance, f);
  f(ParameterInfo{"dt", "s", 1.0, "fixed integration step"}, s.dt);
  f(ParameterInfo{"gravity", "m/s^2", 1.0, "gravity removed in the navigation frame"}, s.gravity);
}

class ZeroVelocityReset : public AlgorithmWith<ZeroVelocityReset, ZvrSettings> {
 public:
  ZeroVelocityReset() : AlgorithmWith(kDefaultZvr) {}
  std::string id() const override { return "ZVR"; }
  std::string description() const override { return "strapdown INS, velocity reset to zero at stance (no filter)"; }

  RunResult run(const RunInput& in) const override {
    const ImuSeries& imu = in.imu;
    const auto& s = settings_;
    RunResult out;
    if (s.alignment.samples < 1 || imu.size() <= static_cast<std::size_t>(s.alignment.samples)) {
      out.diag.failure = "too few samples for the alignment";
      return out;
    }
    auto detected = detect(s.stance, in, s.dt);
    if (!detected.failure.empty()) {
      out.diag.failure = detected.failure;
      return out;
    }
    out.diag.stance = std::move(detected.stance);
    for (auto st : out.diag.stance) out.diag.stance_samples += st;
    const Alignment align = align_static(imu, s.alignment);
    NavState nav;
    nav.C_nb = align.C_nb;
    nav.n_f = nav.C_nb * imu[0].b_f;
    out.n_pos.assign(imu.size(), Vec3::Zero());
    out.diag.P_trace.assign(imu.size(), 0.0);  // no covariance: nothing is estimated
    out.diag.C_nb.assign(imu.size(), nav.C_nb);
    for (std::size_t k = 1; k < imu.size(); ++k) {
      const Vec3 n_pos_prev = nav.n_pos;
      const Mat3 C = rotation_update(nav.C_nb, imu[k].b_omega - align.b_gyro, s.dt);  // eq. (5)
      integrate_step(nav, C, imu[k].b_f, s.dt, s.gravity);                            // eqs. (6)-(8)
      if (out.diag.stance[k]) {  // the whole correction: at rest the foot neither moves nor drifts
        nav.n_vel.setZero();
        nav.n_pos = n_pos_prev;
        ++out.diag.updates;
      }
      if (!nav.n_pos.allFinite() || !nav.n_vel.allFinite()) {  // absurd readings overflow (fuzz finding)
        out.diag.failure = "diverged: non-finite state at sample " + std::to_string(k);
        out.n_pos.resize(k);
        return out;
      }
      out.n_pos[k] = nav.n_pos;
      out.diag.C_nb[k] = nav.C_nb;
    }
    if (out.diag.updates == 0) out.diag.failure = "no zero-velocity update: the detector never found the foot at rest";
    return out;
  }
};

std::unique_ptr<Algorithm> make_zvr() { return std::make_unique<ZeroVelocityReset>(); }

}  // namespace pdr::engine
