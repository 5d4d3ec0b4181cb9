// GAITMAP: gaitmap's RtsKalman (mad-lab-fau/gaitmap, trajectory_reconstruction/trajectory_methods/
// _rts_kalman.py and _kalman_numba_funcs.py) with its ShoeZuptDetector: an open-loop error-state
// Kalman filter with ZUPT and level-walking pseudo-measurements, then a Rauch-Tung-Striebel pass
// over the error states (Simón Colomar, Nilsson and Händel, "Smoothing for ZUPT-aided INSs",
// IPIN 2012; error state after Solà, "Quaternion kinematics for the error-state Kalman filter",
// 2017). Semantics: docs/methods/gaitmap-rts.md.
//
// Why not the shared filter pieces: the engine's EKF step, RTS smoother and strapdown are closed
// loop (the nominal state is corrected at every update) and start from a gravity alignment;
// gaitmap never corrects the nominal state during the forward pass (the error state carries the
// whole drift, up to 100 m/s), starts from the identity orientation, adds Q unscaled by dt and
// applies ZUPT and level walking as one 4-row update in Joseph form. Reusing the shared pieces
// would change its answer by centimetres (docs/methods/gaitmap-rts.md "What is reproduced").
//
// Output frame: gaitmap's own, the sensor frame at sample 0 (no tilt is ever estimated), after
// the input conversion gaitmap's callers apply: an IMU whose z reads gravity negative over the
// first 20 samples is turned 180 degrees about x. gaitmap has n + 1 rows (row 0 the origin before
// sample 0, row i + 1 the state after sample i); n_pos[0] is its row 0 (the engine's p_0 = 0) and
// n_pos[i] its row i + 1 for i >= 1, so the last is gaitmap's final row and row 1 is left out.
// The attitude per sample (diag.C_nb) maps the recorded body axes into that frame.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/algorithm.hpp"
#include "engine/filters/ekf.hpp"
#include "engine/stance/stance.hpp"

namespace pdr::engine {

namespace {

constexpr int kStates = 9;
using Vec9 = VecN<kStates>;
using Mat9 = MatN<kStates>;
constexpr int kPos = 0;  ///< error-state indices (gaitmap's order)
constexpr int kVel = 3;
constexpr int kOri = 6;

/// gaitmap's quaternion, scalar last (x, y, z, w), Hamilton product, body to world.
struct Quat {
  double x = 0.0, y = 0.0, z = 0.0, w = 1.0;
};

/// a (x) b, evaluated in gaitmap's order (fast_quaternion_math.py multiply).
Quat multiply(const Quat& a, const Quat& b) {
  Quat r;
  r.w = a.w * b.w - (a.x * b.x + a.y * b.y + a.z * b.z);
  r.x = (a.w * b.x + b.w * a.x) + (a.y * b.z - a.z * b.y);
  r.y = (a.w * b.y + b.w * a.y) + (a.z * b.x - a.x * b.z);
  r.z = (a.w * b.z + b.w * a.z) + (a.x * b.y - a.y * b.x);
  return r;
}

/// R(q) v = 2 ((u.v) u + w (u x v)) + (w^2 - u.u) v, unnormalised (fast_quaternion_math.py rotate_vector).
Vec3 rotate(const Quat& q, const Vec3& v) {
  const double uv = q.x * v.x() + q.y * v.y() + q.z * v.z();
  const double uu = q.x * q.x + q.y * q.y + q.z * q.z;
  const Vec3 c(q.y * v.z() - q.z * v.y(), q.z * v.x() - q.x * v.z(), q.x * v.y() - q.y * v.x());
  const double s = q.w * q.w - uu;
  return {2.0 * (uv * q.x + q.w * c.x()) + s * v.x(), 2.0 * (uv * q.y + q.w * c.y()) + s * v.y(),
          2.0 * (uv * q.z + q.w * c.z()) + s * v.z()};
}

/// Exp of a rotation vector as gaitmap computes it (rotation_from_angle: sin(theta/2)/theta).
Quat exp_rotation(const Vec3& s) {
  const double theta = std::sqrt(s.x() * s.x() + s.y() * s.y() + s.z() * s.z());
  if (theta == 0.0) return {};
  const double c = std::sin(theta / 2.0) / theta;
  return {c * s.x(), c * s.y(), c * s.z(), std::cos(theta / 2.0)};
}

/// The smoothed orientation as an attitude matrix: Exp(x^s_ori) (x) q, gaitmap's correction
/// (_kalman_numba_funcs.py _rts_kalman_correction_pass: the rotation vector as is, on the left),
/// normalised here (gaitmap leaves its quaternion unnormalised), then back to the recorded body
/// axes when the input was turned (the 180 degree turn about x, its own inverse).
Mat3 smoothed_C_nb(const Quat& q, const Vec3& ori_error, bool turned) {
  const Quat c = multiply(exp_rotation(ori_error), q);
  const Mat3 C = Eigen::Quaterniond(c.w, c.x, c.y, c.z).normalized().toRotationMatrix();
  return turned ? Mat3(C * Eigen::DiagonalMatrix<double, 3>(1.0, -1.0, -1.0)) : C;
}

}  // namespace

namespace {
constexpr StanceSettings gaitmap_stance() {
  StanceSettings s;
  s.detector = StanceDetectorKind::kGaitmap;  // its example's detector; threshold 0 = 2310129700
  return s;
}
}  // namespace

struct GaitmapRtsSettings {
  StanceSettings stance = gaitmap_stance();
  double dt = 0.01;       ///< fixed step 1/fs [s]: the prototype's 100 Hz (gaitmap has no default; formats set theirs)
  double gravity = 9.81;  ///< gaitmap's GRAV [m/s^2]
  double zupt_variance = 1e-7;              ///< R of the velocity rows [(m/s)^2] (gaitmap: 10e-8)
  double velocity_error_variance = 1e6;     ///< Q velocity block per step [(m/s)^2] (gaitmap: 10e5)
  double orientation_error_variance = 0.1;  ///< Q orientation block per step [rad^2] (gaitmap: 10e-2)
  bool level_walking = true;                ///< height pseudo-measurement at every ZUPT
  double level_walking_variance = 1e-7;     ///< its R [m^2] (gaitmap: 10e-8)
};
inline constexpr GaitmapRtsSettings kDefaultGaitmapRts{};

template <class F>
void visit_parameters(GaitmapRtsSettings& s, F&& f) {
  visit_parameters(s.stance, f);
  f(ParameterInfo{"dt", "s", 1.0, "fixed step 1/fs (gaitmap divides by fs = 1/dt and ignores the timestamps)"}, s.dt);
  f(ParameterInfo{"gravity", "m/s^2", 1.0, "gravity removed on the output frame's z (gaitmap's GRAV)"}, s.gravity);
  f(ParameterInfo{"ekf.zupt_variance", "m^2/s^2", 1.0, "ZUPT velocity measurement variance"}, s.zupt_variance);
  f(ParameterInfo{"ekf.velocity_error_variance", "m^2/s^2", 1.0,
                  "process noise of the velocity error, added every step"},
    s.velocity_error_variance);
  f(ParameterInfo{"ekf.orientation_error_variance", "rad^2", 1.0,
                  "process noise of the orientation error, added every step"},
    s.orientation_error_variance);
  f(ParameterInfo{"ekf.level_walking", "bool", 1.0, "add the height = 0 pseudo-measurement at every ZUPT"},
    s.level_walking);
  f(ParameterInfo{"ekf.level_walking_variance", "m^2", 1.0, "level-walking height measurement variance"},
    s.level_walking_variance);
}

namespace {

struct Nominal {
  Vec3 p = Vec3::Zero();  ///< position [m], output frame
  Vec3 v = Vec3::Zero();  ///< velocity [m/s]
  Quat q;                 ///< sensor to output frame, never normalised (as gaitmap)
};

/// Error state and covariance of one state k: prior (after prediction) and posterior.
struct ErrorState {
  Vec9 x = Vec9::Zero();
  Mat9 P = Mat9::Zero();
};

struct Step {
  ErrorState prior;       ///< x-_{k}, P-_{k}
  ErrorState posterior;   ///< x+_{k}, P+_{k}
  Vec3 f = Vec3::Zero();  ///< specific force rotated with the new orientation (F's attitude block)
};

class Forward {
 public:
  explicit Forward(const GaitmapRtsSettings& s) : s_(s), fs_(1.0 / s.dt) {
    Q_.block<3, 3>(kVel, kVel) = s.velocity_error_variance * Mat3::Identity();
    Q_.block<3, 3>(kOri, kOri) = s.orientation_error_variance * Mat3::Identity();
  }
  const Mat9& Q() const { return Q_; }

  /// F_i: I, (1/fs) I from velocity into position, -[f]x / fs from orientation into velocity.
  Mat9 transition(const Vec3& f) const {
    Mat9 F = Mat9::Identity();
    F.block<3, 3>(kPos, kVel) = (1.0 / fs_) * Mat3::Identity();
    F.block<3, 3>(kVel, kOri) = (-skew(f)) / fs_;
    return F;
  }

  /// State i -> i + 1 on sample (b_f [m/s^2], b_omega [rad/s]); `zupt` applies the update.
  Step step(Nominal& n, const ErrorState& post, const ImuSample& m, bool zupt) const {
    Step out;
    // Nominal integration: body-frame increment, acceleration rotated with the new orientation,
    // position from the old velocity plus the half-acceleration term.
    n.q = multiply(n.q, exp_rotation(m.b_omega / fs_));
    out.f = rotate(n.q, m.b_f);
    const Vec3 a = out.f - Vec3(0.0, 0.0, s_.gravity);
    n.p = (n.p + n.v / fs_) + (0.5 * a) / (fs_ * fs_);
    n.v = n.v + a / fs_;
    const Mat9 F = transition(out.f);
    out.prior.x = F * post.x;
    out.prior.P = (F * post.P) * F.transpose() + Q_;
    out.posterior = out.prior;
    if (zupt) {
      if (s_.level_walking)
        update<4>(n, out);
      else
        update<3>(n, out);  // gaitmap's 4th row is then masked out: the same as 3 rows
    }
    return out;
  }

 private:
  /// z = (v, p_z) of the nominal state against H x: velocity rows 3, 4, 5 and height row 2.
  /// S is inverted by partial-pivoting LU (a solve), not gaitmap's SVD pseudo-inverse: S's
  /// condition number is ~1e13 and the SVD loses 1e-6 .. 4e-5 m of the exact answer there.
  template <int M>
  void update(const Nominal& n, Step& st) const {
    constexpr std::array<int, 4> rows{kVel, kVel + 1, kVel + 2, kPos + 2};
    const Mat9& Pm = st.prior.P;
    Eigen::Matrix<double, M, 1> y;
    Eigen::Matrix<double, kStates, M> PHt;
    Eigen::Matrix<double, M, M> S;
    const double z[4] = {n.v.x(), n.v.y(), n.v.z(), n.p.z()};
    for (int r = 0; r < M; ++r) {
      const auto ir = static_cast<std::size_t>(r);
      y(r) = z[ir] - st.prior.x(rows[ir]);
      PHt.col(r) = Pm.col(rows[ir]);
      for (int c = 0; c < M; ++c) S(r, c) = Pm(rows[ir], rows[static_cast<std::size_t>(c)]);
      S(r, r) += r < 3 ? s_.zupt_variance : s_.level_walking_variance;
    }
    // K = P H^T S^-1, i.e. K^T = S^-T (P H^T)^T.
    const Eigen::Matrix<double, kStates, M> K = S.transpose().partialPivLu().solve(PHt.transpose()).transpose();
    st.posterior.x = st.prior.x + K * y;
    // Joseph form: (I - K H) P- (I - K H)^T + K R K^T.
    Mat9 A = Mat9::Identity();
    Eigen::Matrix<double, M, M> R = Eigen::Matrix<double, M, M>::Zero();
    for (int r = 0; r < M; ++r) {
      A.col(rows[static_cast<std::size_t>(r)]) -= K.col(r);
      R(r, r) = r < 3 ? s_.zupt_variance : s_.level_walking_variance;
    }
    st.posterior.P = (A * Pm) * A.transpose() + (K * R) * K.transpose();
  }

  const GaitmapRtsSettings& s_;
  double fs_;
  Mat9 Q_ = Mat9::Zero();
};

}  // namespace

class GaitmapRts : public AlgorithmWith<GaitmapRts, GaitmapRtsSettings> {
 public:
  GaitmapRts() : AlgorithmWith(kDefaultGaitmapRts) {}
  std::string id() const override { return "GAITMAP"; }
  std::string description() const override {
    return "gaitmap's RtsKalman: open-loop ZUPT + level-walking error-state filter, RTS-smoothed (offline), its SHOE "
           "detector";
  }

  RunResult run(const RunInput& in) const override {
    RunResult out;
    const auto& s = settings_;
    const std::size_t n = in.imu.size();
    if (n < 2) {
      out.diag.failure = "GAITMAP needs at least 2 samples, got " + std::to_string(n);
      return out;
    }
    if (!(s.dt > 0.0) || !std::isfinite(s.dt)) {
      out.diag.failure = "GAITMAP needs dt > 0";
      return out;
    }
    // gaitmap needs gravity on +z at rest; a z-down IMU is turned 180 degrees about x, as
    // gaitmap's callers feed such recordings (docs/methods/gaitmap-rts.md "Inputs and frames").
    double z0 = 0.0;
    const std::size_t lead = std::min<std::size_t>(20, n);
    for (std::size_t k = 0; k < lead; ++k) z0 += in.imu[k].b_f.z();
    ImuSeries imu = in.imu;
    const bool turned = z0 / static_cast<double>(lead) < 0.0;
    if (turned)
      for (auto& m : imu) {
        m.b_f = Vec3(m.b_f.x(), -m.b_f.y(), -m.b_f.z());
        m.b_omega = Vec3(m.b_omega.x(), -m.b_omega.y(), -m.b_omega.z());
      }
    RunInput converted(imu);
    converted.labels = in.labels;
    converted.truth_pos = in.truth_pos;
    auto detected = detect(s.stance, converted, s.dt);
    if (!detected.failure.empty()) {
      out.diag.failure = detected.failure;
      return out;
    }
    const auto& zupt = detected.stance;

    // Forward pass, keeping a checkpoint every `seg` states: the backward pass replays one
    // segment at a time (the step is deterministic), so memory grows with sqrt(n), not n.
    const Forward fwd(s);
    const auto seg = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
    struct Checkpoint {
      Nominal nominal;
      ErrorState posterior;
    };
    std::vector<Checkpoint> checkpoints;
    std::vector<Vec3> nominal_p(n + 1), nominal_v(n + 1);
    Nominal nom;
    ErrorState post;
    post.P = fwd.Q();  // P_0 = Q, x_0 = 0, identity orientation, no alignment
    for (std::size_t i = 0; i < n; ++i) {
      if (i % seg == 0) checkpoints.push_back({nom, post});
      nominal_p[i] = nom.p;
      nominal_v[i] = nom.v;
      post = fwd.step(nom, post, imu[i], zupt[i] != 0).posterior;
      out.diag.updates += zupt[i] != 0;
    }
    nominal_p[n] = nom.p;
    nominal_v[n] = nom.v;
    if (!post.x.allFinite() || !nom.p.allFinite() || !nom.v.allFinite()) {
      out.diag.failure = "diverged: GAITMAP's forward pass is non-finite";
      return out;
    }

    // Backward pass on the error states: x^s_i = x+_i + G_i (x^s_{i+1} - x-_{i+1}) with
    // G_i = P+_i F_i^T (P-_{i+1})^-1, applied as a solve with P-_{i+1} (partial-pivoting LU).
    out.n_pos.resize(n);
    out.diag.n_vel.resize(n);
    out.diag.C_nb.resize(n);
    Vec9 xs = post.x;  // x^s_N = x+_N
    out.n_pos[n - 1] = nominal_p[n] - xs.segment<3>(kPos);
    out.diag.n_vel[n - 1] = nominal_v[n] - xs.segment<3>(kVel);
    out.diag.C_nb[n - 1] = smoothed_C_nb(nom.q, xs.segment<3>(kOri), turned);
    std::vector<Step> steps(seg);
    std::vector<Quat> seg_q(seg + 1);  // the replayed nominal orientation of states a .. b
    for (std::size_t c = checkpoints.size(); c-- > 0;) {
      const std::size_t a = c * seg, b = std::min(n, a + seg);
      Nominal replay = checkpoints[c].nominal;
      ErrorState p_post = checkpoints[c].posterior;
      seg_q[0] = replay.q;
      for (std::size_t i = a; i < b; ++i) {
        steps[i - a] = fwd.step(replay, p_post, imu[i], zupt[i] != 0);
        p_post = steps[i - a].posterior;
        seg_q[i - a + 1] = replay.q;
      }
      for (std::size_t i = b; i-- > a;) {
        const Step& next = steps[i - a];  // state i + 1
        const ErrorState& here = i == a ? checkpoints[c].posterior : steps[i - a - 1].posterior;
        const Vec9 d = next.prior.P.partialPivLu().solve(xs - next.prior.x);
        xs = here.x + here.P * (fwd.transition(next.f).transpose() * d);
        if (i != 1) {  // gaitmap's row 1 is left out: n_pos starts at its origin, ends at its last row
          const std::size_t row = i == 0 ? 0 : i - 1;
          out.n_pos[row] = nominal_p[i] - xs.segment<3>(kPos);
          out.diag.n_vel[row] = nominal_v[i] - xs.segment<3>(kVel);
          out.diag.C_nb[row] = smoothed_C_nb(seg_q[i - a], xs.segment<3>(kOri), turned);
        }
      }
    }
    fail_if_not_finite(out, "the smoothed state");  // the run contract, as the other smoothers
    if (!out.ok()) {
      out.n_pos.clear();
      return out;
    }
    out.diag.stance = std::move(detected.stance);
    for (auto st : out.diag.stance) out.diag.stance_samples += st;
    return out;
  }
};

std::unique_ptr<Algorithm> make_gaitmap() { return std::make_unique<GaitmapRts>(); }

}  // namespace pdr::engine
