// XIO: x-io Technologies' Gait-Tracking method (AHRS with acceleration rejection, moving
// detection from the Earth acceleration with margins, per-period linear velocity drift removal),
// exactly as docs/methods/xio-gait-tracking.md describes it (engine/filters/xio_gait_tracking.hpp). Positions are in
// the AHRS's NWU frame (x North, y West, z Up, heading 0 at the end of initialisation).
#include <Eigen/Geometry>
#include <cmath>

#include "engine/algorithm.hpp"
#include "engine/ins/mpu6050.hpp"
#include "engine/filters/xio_gait_tracking.hpp"

namespace pdr::engine {

struct XioSettings {
  double dt = 0.01;                    ///< nominal step [s]; fs = round(1 / dt) sets the constants (s2)
  bool use_timestamps = true;          ///< steps from the time column (s3); false: every step is dt
  double input_g = kReferenceGravity;  ///< 1 g in the recording's m/s^2 (the loader's g, csv_format.cpp)
};
inline constexpr XioSettings kDefaultXio{};

template <class F>
void visit_parameters(XioSettings& s, F&& f) {
  f(ParameterInfo{"dt", "s", 1.0, "nominal step: the sample rate round(1/dt) sets timeouts and margins"}, s.dt);
  f(ParameterInfo{"time.use_timestamps", "bool", 1.0, "integrate over the recorded steps instead of dt"},
    s.use_timestamps);
  f(ParameterInfo{"input.g", "m/s^2", 1.0, "value of 1 g the recording's accelerations were converted with"},
    s.input_g);
}

class XioGaitTracking : public AlgorithmWith<XioGaitTracking, XioSettings> {
 public:
  XioGaitTracking() : AlgorithmWith(kDefaultXio) {}
  std::string id() const override { return "XIO"; }
  std::string description() const override {
    return "x-io Gait-Tracking: Fusion AHRS, moving periods with margins, linear velocity drift removal (offline)";
  }

  RunResult run(const RunInput& input) const override {
    const auto& imu = input.imu;
    const auto& s = settings_;
    RunResult out;
    const double fs = s.dt > 0.0 ? std::round(1.0 / s.dt) : 0.0;
    if (!(fs >= 10.0 && fs <= 1e5) || !(s.input_g > 0.0)) {
      out.diag.failure = "XIO needs 1e-5 s <= dt <= 0.1 s (a margin of at least one sample) and input.g > 0";
      return out;
    }
    const std::size_t n = imu.size();
    // Back to the library's units (s2). The loader multiplied the parsed decimal by pi/180 or
    // g in double; dividing by the same factor lands within an ulp of double of the parsed value,
    // and float() of it equals float() of the parsed value on every sample of both x-io walks
    // (tests/engine/algorithms/xio_test.cpp checks all of them).
    XioInput in;
    in.t_s.resize(n);
    in.gyro_dps.resize(n);
    in.accel_g.resize(n);
    std::vector<double> dt(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < 3; ++k) {
        const auto kk = static_cast<Eigen::Index>(k);
        in.gyro_dps[i][k] = static_cast<float>(imu[i].b_omega[kk] / kRadPerDeg);
        in.accel_g[i][k] = static_cast<float>(imu[i].b_f[kk] / s.input_g);
      }
      in.t_s[i] = s.use_timestamps ? imu[i].t_s : static_cast<double>(i) * s.dt;
      if (i > 0) dt[i] = in.t_s[i] - in.t_s[i - 1];  // s3: every row kept, zero steps included
    }
    const auto tr = xio_gait_tracking(in, dt, static_cast<unsigned>(fs));

    out.n_pos = tr.n_pos;
    out.diag.stance.resize(n);
    out.diag.b_gyro.resize(n);
    out.diag.C_nb.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& q = tr.fusion.q[i];  // the AHRS's sensor-to-NWU quaternion, binary32, renormalised in double
      out.diag.C_nb[i] = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
      out.diag.stance[i] = tr.moving[i] ? 0 : 1;
      out.diag.stance_samples += out.diag.stance[i];
      const auto& b = tr.fusion.gyro_offset_dps[i];
      out.diag.b_gyro[i] = Vec3(b[0], b[1], b[2]) * kRadPerDeg;
      if (!out.n_pos[i].allFinite() && out.diag.failure.empty())
        out.diag.failure = "diverged: non-finite state at sample " + std::to_string(i);
    }
    out.diag.updates = tr.periods.size();  // one velocity correction per moving period
    return out;
  }
};

std::unique_ptr<Algorithm> make_xio() { return std::make_unique<XioGaitTracking>(); }

}  // namespace pdr::engine
