#include "engine/filters/iez_filter.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "engine/filters/error_state.hpp"
#include "engine/filters/measurements.hpp"
#include "engine/filters/rts_smoother.hpp"
#include "engine/ins/strapdown.hpp"

namespace pdr::engine {

namespace {

template <class L>
VecN<L::kSize> process_noise(const IezSettings& s, double dt) {
  VecN<L::kSize> q = VecN<L::kSize>::Zero();  // Q = diag(sigma dt)^2 (reference), eq. (16)
  q.template segment<3>(L::kAtt).setConstant((s.sigma_gyro * dt) * (s.sigma_gyro * dt));
  q.template segment<3>(L::kVel).setConstant((s.sigma_accel * dt) * (s.sigma_accel * dt));
  if constexpr (L::kHasBiases) {  // random walks: variance grows by sigma^2 dt
    q.template segment<3>(L::kGyroBias).setConstant(s.sigma_gyro_bias_rw * s.sigma_gyro_bias_rw * dt);
    q.template segment<3>(L::kAccelBias).setConstant(s.sigma_accel_bias_rw * s.sigma_accel_bias_rw * dt);
  }
  return q;
}

/// The stance update's residual: [v^n] for 9 states, [v^n, w - b_w] for 15 (eqs. 13-15, 29).
template <class L>
using StanceResidual = VecN<L::kHasBiases ? 6 : 3>;

/// The stance measurement from its residual, the same in the forward pass and the smoother's replay.
template <class L>
auto stance_measurement(const StanceResidual<L>& z, const IezSettings& s) {
  if constexpr (L::kHasBiases)
    return zupt_zaru_selection<L>(z.template head<3>(), z.template tail<3>(), s.sigma_zupt, s.sigma_zaru);
  else
    return zupt_selection<L>(z, s.sigma_zupt);
}

/// What forward step k reads of the steps before it beside the covariance: the nominal state, the
/// biases, the orientation filter's quaternions, the step and its noise, the floor (49 doubles
/// for 15 states). The smoother keeps a copy every kRtsSegment samples (its P beside it) and
/// replays a segment from it with the same code, so it needs no per-sample log.
template <class L>
struct IezState {
  NavState nav;
  Vec3 b_gyro = Vec3::Zero(), b_accel = Vec3::Zero();
  Vec4 q = Vec4(1.0, 0.0, 0.0, 0.0);       ///< Madgwick's quaternion
  Vec4 q_next = Vec4(1.0, 0.0, 0.0, 0.0);  ///< the next one, computed ahead (q_ahead)
  double dt = 0.0;                         ///< the step of the last integrated sample [s]
  VecN<L::kSize> q_diag = VecN<L::kSize>::Zero();
  double floor_height = std::numeric_limits<double>::quiet_NaN();  ///< n_pos.z of the first stance [m]
};

/// The inputs of every step, fixed for the run.
struct IezContext {
  const ImuSeries& imu;
  std::size_t n;  ///< imu.size(), read once: through the reference each step would re-read it
  const IezSettings& s;
  Orientation orientation;
  const TimeSteps& steps;
  const std::vector<std::uint8_t>& stance;
  bool q_ahead;
};

/// Forward step k-1 -> k on x and ekf (the filter). With kRecord (the smoother's replay), also
/// records F and the updates of the step into `rec` as the smoother needs them; the forward pass
/// (kRecord false, rec unused) compiles without the record's branches and stores, and its
/// update's factors stay a local of the update (docs/results/speed.md, "Inlining in the IEZ
/// step"). Returns the number of stance updates applied (0 or 1).
template <class L, bool kRecord>
std::size_t forward_step(IezState<L>& x, ErrorStateEkf<L::kSize>& ekf, std::size_t k, const IezContext& c,
                         RtsStep<L::kSize>* rec) {
  const IezSettings& s = c.s;
  const ImuSeries& imu = c.imu;
  const double step_scale = 1.0 + s.fault.step_error;  // 1 unless a fault is injected
  if (s.time.use_timestamps && c.steps.dt[k] * step_scale != x.dt) {
    x.dt = c.steps.dt[k] * step_scale;
    x.q_diag = process_noise<L>(s, x.dt);
  }
  const double dt = x.dt;
  if (dt == 0.0) {                                // a dropped sample (time_step.hpp): the state carries over unchanged
    if constexpr (kRecord) rec->F.setIdentity();  // F = I, no noise, no update
    return 0;
  }
  NavState& nav = x.nav;
  const Vec3 w = imu[k].b_omega - x.b_gyro;
  const Vec3 f = imu[k].b_f - x.b_accel;
  Mat3 C_new;
  if (c.orientation == Orientation::kMadgwick) {
    x.q = c.q_ahead ? x.q_next : madgwick_update(x.q, w, f, s.madgwick.beta, dt);  // eq. (26)
    if (c.q_ahead && k + 1 < c.n)
      x.q_next = madgwick_update(x.q, imu[k + 1].b_omega - x.b_gyro, imu[k + 1].b_f - x.b_accel, s.madgwick.beta, dt);
    C_new = quat_to_C_nb(x.q);  // eq. (25)
  } else {
    C_new = rotation_update(nav.C_nb, w, dt);  // eq. (5)
  }
  const Vec3 n_f = integrate_step(nav, C_new, f, dt, s.gravity);                  // eqs. (6)-(8), trapezoid
  if (s.fault.velocity_bias != 0.0) nav.n_pos.x() += s.fault.velocity_bias * dt;  // an injected fault only
  const auto F = transition_blocks<L>(n_f, nav.C_nb, dt);
  ekf.predict(F, x.q_diag);  // blockwise F P F^T
  if constexpr (kRecord) rec->F = F.dense();
  if (!c.stance[k]) return 0;
  StanceResidual<L> z;  // H selects states: the update works on sub-blocks of P
  if constexpr (L::kHasBiases)
    z << nav.n_vel, w;
  else
    z = nav.n_vel;
  const auto correct = [&](const VecN<L::kSize>& dx) {  // eq. (17); the error state is 0 again
    nav.C_nb = attitude_correction(nav.C_nb, dx.template segment<3>(L::kAtt));
    nav.n_vel -= dx.template segment<3>(L::kVel);
    nav.n_pos -= dx.template segment<3>(L::kPos);
    if constexpr (L::kHasBiases) {
      x.b_gyro += dx.template segment<3>(L::kGyroBias);
      x.b_accel += dx.template segment<3>(L::kAccelBias);
    }
  };
  const auto update = [&](const auto& m) {  // with the smoother's record of the update's factors
    if constexpr (kRecord) {
      SelectionFactors<L::kSize, std::decay_t<decltype(m)>::kRows> factors;
      correct(ekf.update(m, factors));
      rec->add(m, factors);
    } else {
      correct(ekf.update(m));
    }
  };
  update(stance_measurement<L>(z, s));
  if (s.floor_level) {  // then the level floor, a second update on the corrected state
    if (std::isnan(x.floor_height)) {
      x.floor_height = nav.n_pos.z();  // the first stance defines the floor
    } else {
      update(level_floor_selection<L>(nav.n_pos.z() - x.floor_height, s.floor_sigma));
    }
  }
  if (c.orientation == Orientation::kMadgwick && s.madgwick.feedback) x.q = C_nb_to_quat(nav.C_nb);
  return 1;
}

/// Checkpoint spacing of the smoother: a replayed segment stays in cache (64 steps of 5.8 kB);
/// checkpoints cost (1.8 + 0.4) kB / 64 = 34 bytes per sample (15 states: P and IezState).
/// sqrt(n) would save memory, but on the x-io long walk (168-step segments) the 9-state smoother
/// ran 2 x slower.
constexpr std::size_t kRtsSegment = 64;

/// Backward pass: replays each segment from its checkpoint with forward_step, then corrects
/// n_pos, n_vel, C_nb and the biases of every sample by the smoothed error (attitude, position and
/// velocity errors are estimate minus truth, biases truth minus estimate: the signs of the
/// forward correction, error_state.hpp).
template <class L>
void rts_smooth(RunResult& out, const std::vector<IezState<L>>& checkpoints, RtsSmoother<L::kSize>& rts,
                const IezContext& c) {
  constexpr int N = L::kSize;
  auto& diag = out.diag;
  IezState<L> x;
  ErrorStateEkf<N> ekf;
  rts.smooth(
      [&](std::size_t k, const MatN<N>& P_prev, RtsStep<N>& st) {
        if ((k - 1) % kRtsSegment == 0) x = checkpoints[(k - 1) / kRtsSegment];  // a segment starts
        ekf.P = P_prev;  // the forward pass's P (checkpoint or the replay's previous step)
        forward_step<L, true>(x, ekf, k, c, &st);
        st.P_post = ekf.P;
      },
      [&](std::size_t k, const VecN<N>& e) {
        out.n_pos[k] -= e.template segment<3>(L::kPos);
        diag.n_vel[k] -= e.template segment<3>(L::kVel);
        diag.C_nb[k] = attitude_correction(diag.C_nb[k], e.template segment<3>(L::kAtt));  // eq. (17)
        if constexpr (L::kHasBiases) {
          diag.b_gyro[k] += e.template segment<3>(L::kGyroBias);
          diag.b_accel[k] += e.template segment<3>(L::kAccelBias);
        }
      });
}

template <class L>
RunResult run_layout(const RunInput& in, const IezSettings& s, Orientation orientation) {
  const ImuSeries& imu = in.imu;
  RunResult out;
  auto& diag = out.diag;
  const std::size_t n = imu.size();
  if (s.alignment.samples < 1 || n < static_cast<std::size_t>(s.alignment.samples) + 1) {
    diag.failure = "too few samples: " + std::to_string(n) + ", the alignment needs " +
                   std::to_string(s.alignment.samples) + " at rest plus one";
    return out;
  }
  auto detected = detect(s.stance, in, s.dt);
  if (!detected.failure.empty()) {
    diag.failure = detected.failure;
    return out;
  }
  diag.stance = std::move(detected.stance);
  for (auto st : diag.stance) diag.stance_samples += st;

  const Alignment align = align_static(imu, s.alignment);
  IezState<L> x;
  ErrorStateEkf<L::kSize> ekf;
  x.b_gyro = align.b_gyro;
  x.b_accel = align.b_accel;
  x.nav.C_nb = align.C_nb;
  x.nav.n_f = align.C_nb * (imu[0].b_f - x.b_accel);  // f^n_0 = C_0 f_0
  x.q = C_nb_to_quat(align.C_nb);                     // Madgwick's q_0 (section 7)
  if constexpr (L::kHasBiases) {
    ekf.P.diagonal().template segment<3>(L::kGyroBias).setConstant(s.prior_gyro_bias * s.prior_gyro_bias);
    ekf.P.diagonal().template segment<3>(L::kAccelBias).setConstant(s.prior_accel_bias * s.prior_accel_bias);
  }
  x.dt = s.dt * (1.0 + s.fault.step_error);  // per step from the timestamps when s.time.use_timestamps (time_step.hpp)
  x.q_diag = process_noise<L>(s, x.dt);
  const TimeSteps steps = s.time.use_timestamps ? compute_time_steps(imu, s.dt, s.time) : TimeSteps{};
  if (!steps.report.failure.empty()) {
    diag.failure = steps.report.failure;
    return out;
  }

  // The smoother's memory before the outputs (rts_smoother.hpp, steps_).
  RtsSmoother<L::kSize> rts(s.smoother_rts ? n : 0, kRtsSegment);
  std::vector<IezState<L>> checkpoints;  // the state at every kRtsSegment-th sample
  if (s.smoother_rts) checkpoints.reserve((n - 1) / kRtsSegment + 1);
  out.n_pos.resize(n);
  out.n_pos[0] = x.nav.n_pos;
  diag.n_vel.resize(n);
  diag.n_vel[0] = x.nav.n_vel;
  diag.C_nb.resize(n);
  diag.C_nb[0] = x.nav.C_nb;
  diag.P_trace.resize(n);
  diag.P_trace[0] = ekf.P.trace();
  if constexpr (L::kHasBiases) {
    diag.b_gyro.resize(n);
    diag.b_accel.resize(n);
    diag.b_gyro[0] = x.b_gyro;
    diag.b_accel[0] = x.b_accel;
  }

  // Without feedback and bias states (and with the fixed step), Madgwick's q does not depend on
  // the filter: step k+1's quaternion is computed at step k before the EKF algebra, so the
  // square roots and divisions of eq. (26) overlap that work instead of stalling it (docs/results/speed.md).
  // Same function, same inputs: the same numbers.
  const bool q_ahead =
      orientation == Orientation::kMadgwick && !s.madgwick.feedback && !L::kHasBiases && !s.time.use_timestamps;
  x.q_next = x.q;
  if (q_ahead)
    x.q_next = madgwick_update(x.q, imu[1].b_omega - x.b_gyro, imu[1].b_f - x.b_accel, s.madgwick.beta, x.dt);
  const IezContext c{imu, n, s, orientation, steps, diag.stance, q_ahead};

  if (s.smoother_rts) rts.store(0, ekf.P);
  for (std::size_t k = 1; k < n; ++k) {
    if (s.smoother_rts && (k - 1) % kRtsSegment == 0) checkpoints.push_back(x);
    diag.updates += forward_step<L, false>(x, ekf, k, c, nullptr);
    if (!x.nav.n_pos.allFinite() || !x.nav.n_vel.allFinite()) {
      diag.failure = "diverged: non-finite state at sample " + std::to_string(k);
      out.n_pos.resize(k);
      return out;
    }
    out.n_pos[k] = x.nav.n_pos;
    diag.n_vel[k] = x.nav.n_vel;
    diag.C_nb[k] = x.nav.C_nb;
    diag.P_trace[k] = ekf.P.trace();
    if (s.smoother_rts) rts.store(k, ekf.P);
    if constexpr (L::kHasBiases) {
      diag.b_gyro[k] = x.b_gyro;
      diag.b_accel[k] = x.b_accel;
    }
  }
  if (diag.updates == 0) diag.failure = "no zero-velocity update: the detector never found the foot at rest";
  if (s.smoother_rts && diag.failure.empty()) {
    rts_smooth<L>(out, checkpoints, rts, c);
    fail_if_not_finite(out, "the smoothed state");
  }
  return out;
}

}  // namespace

RunResult run_iez(const RunInput& in, const IezSettings& given, int states, Orientation orientation) {
  IezSettings s = given;  // durations in seconds become samples at the nominal rate
  if (s.alignment_seconds > 0.0) s.alignment.samples = samples_in(s.alignment_seconds, s.dt);
  if (s.fault.alignment_shortfall != 0.0) {
    s.alignment.samples -= samples_in(s.fault.alignment_shortfall, s.dt);
    if (s.alignment.samples < 1) {
      RunResult out;
      out.diag.failure = "fault.alignment_shortfall leaves no alignment window";
      return out;
    }
  }
  if (states == 15) return run_layout<ErrorState15>(in, s, orientation);
  return run_layout<ErrorState9>(in, s, orientation);
}

}  // namespace pdr::engine
