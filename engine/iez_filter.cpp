#include "engine/iez_filter.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "engine/error_state.hpp"
#include "engine/measurements.hpp"
#include "engine/rts_smoother.hpp"
#include "engine/strapdown.hpp"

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

/// What the RTS replay needs of forward step k: F's inputs (C_nb as a quaternion, f^n, dt) and
/// the stance residuals. 15 states: 15 doubles = 120 bytes per sample; 9 states: 12 = 96 bytes.
template <class L>
struct StepLog {
  Vec4 q_nb = Vec4(1.0, 0.0, 0.0, 0.0);
  Vec3 n_f = Vec3::Zero();
  double dt = 0.0;  ///< 0: a dropped sample, F = I and no noise
  StanceResidual<L> z = StanceResidual<L>::Zero();
  double z_floor = std::numeric_limits<double>::quiet_NaN();  ///< level-floor residual; NaN: no floor update
};

/// Checkpoint spacing of the smoother: a replayed segment stays in cache (64 steps of 7.6 kB);
/// checkpoints cost 1.8 kB / 64 = 28 bytes per sample (15 states). sqrt(n) would save memory,
/// but on the x-io long walk (168-step segments) the 9-state smoother ran 2 x slower.
constexpr std::size_t kRtsSegment = 64;

/// Backward pass: corrects n_pos, n_vel and the biases of every sample by the smoothed error
/// (attitude, position and velocity errors are estimate minus truth, biases truth minus
/// estimate: the signs of the forward correction, error_state.hpp).
template <class L>
void rts_smooth(RunResult& out, const std::vector<StepLog<L>>& log, const RtsSmoother<L::kSize>& rts,
                const IezSettings& s) {
  constexpr int N = L::kSize;
  auto& diag = out.diag;
  rts.smooth(
      [&](std::size_t k, const MatN<N>& P_prev, RtsStep<N>& st) {
        const auto& g = log[k];
        ErrorStateEkf<N> ekf;
        ekf.P = P_prev;
        st.F.setIdentity();  // a dropped sample: F = I, no noise, no update
        if (g.dt > 0.0) {
          const auto F = transition_blocks<L>(g.n_f, quat_to_C_nb(g.q_nb), g.dt);
          ekf.predict(F, process_noise<L>(s, g.dt));
          st.F = F.dense();
          if (diag.stance[k]) {  // the forward pass's updates, in its order
            const auto m = stance_measurement<L>(g.z, s);
            st.add(rts_update(ekf.P, m));
            ekf.update(m);
            if (!std::isnan(g.z_floor)) {
              const auto floor = level_floor_selection<L>(g.z_floor, s.sigma_floor);
              st.add(rts_update(ekf.P, floor));
              ekf.update(floor);
            }
          }
        }
        st.P_post = ekf.P;
      },
      [&](std::size_t k, const VecN<N>& e) {
        out.n_pos[k] -= e.template segment<3>(L::kPos);
        diag.n_vel[k] -= e.template segment<3>(L::kVel);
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
  Vec3 b_gyro = align.b_gyro, b_accel = align.b_accel;
  NavState nav;
  nav.C_nb = align.C_nb;
  nav.n_f = align.C_nb * (imu[0].b_f - b_accel);  // f^n_0 = C_0 f_0
  Vec4 q = C_nb_to_quat(align.C_nb);              // Madgwick's q_0 (section 7)

  ErrorStateEkf<L::kSize> ekf;
  if constexpr (L::kHasBiases) {
    ekf.P.diagonal().template segment<3>(L::kGyroBias).setConstant(s.prior_gyro_bias * s.prior_gyro_bias);
    ekf.P.diagonal().template segment<3>(L::kAccelBias).setConstant(s.prior_accel_bias * s.prior_accel_bias);
  }
  const double step_scale = 1.0 + s.fault.step_error;  // 1 unless a fault is injected
  double dt = s.dt * step_scale;  // per step from the timestamps when s.time.use_timestamps (time_step.hpp)
  VecN<L::kSize> q_diag = process_noise<L>(s, dt);
  const TimeSteps steps = s.time.use_timestamps ? compute_time_steps(imu, s.dt, s.time) : TimeSteps{};
  if (!steps.report.failure.empty()) {
    diag.failure = steps.report.failure;
    return out;
  }

  out.n_pos.resize(n);
  out.n_pos[0] = nav.n_pos;
  diag.n_vel.resize(n);
  diag.n_vel[0] = nav.n_vel;
  std::vector<StepLog<L>> log(s.smoother_rts ? n : 0);
  RtsSmoother<L::kSize> rts(s.smoother_rts ? n : 0, kRtsSegment);
  if (s.smoother_rts) rts.store(0, ekf.P);
  double floor_height = std::numeric_limits<double>::quiet_NaN();  // n_pos.z of the first stance [m]
  diag.P_trace.resize(n);
  diag.P_trace[0] = ekf.P.trace();
  if constexpr (L::kHasBiases) {
    diag.b_gyro.resize(n);
    diag.b_accel.resize(n);
    diag.b_gyro[0] = b_gyro;
    diag.b_accel[0] = b_accel;
  }

  // Without feedback and bias states (and with the fixed step), Madgwick's q does not depend on
  // the filter: step k+1's quaternion is computed at step k before the EKF algebra, so the
  // square roots and divisions of eq. (26) overlap that work instead of stalling it (issue 7).
  // Same function, same inputs: the same numbers.
  const bool q_ahead = orientation == Orientation::kMadgwick && !s.madgwick.feedback && !L::kHasBiases &&
                       !s.time.use_timestamps;
  Vec4 q_next = q;
  if (q_ahead) q_next = madgwick_update(q, imu[1].b_omega - b_gyro, imu[1].b_f - b_accel, s.madgwick.beta, dt);

  for (std::size_t k = 1; k < n; ++k) {
    if (s.time.use_timestamps && steps.dt[k] * step_scale != dt) {
      dt = steps.dt[k] * step_scale;
      q_diag = process_noise<L>(s, dt);
    }
    if (dt == 0.0) {  // a dropped sample (time_step.hpp): the state carries over unchanged
      out.n_pos[k] = nav.n_pos;
      diag.n_vel[k] = nav.n_vel;
      if (s.smoother_rts) rts.store(k, ekf.P);  // log[k].dt = 0: the replay keeps P
      diag.P_trace[k] = diag.P_trace[k - 1];
      if constexpr (L::kHasBiases) {
        diag.b_gyro[k] = b_gyro;
        diag.b_accel[k] = b_accel;
      }
      continue;
    }
    const Vec3 w = imu[k].b_omega - b_gyro;
    const Vec3 f = imu[k].b_f - b_accel;
    Mat3 C_new;
    if (orientation == Orientation::kMadgwick) {
      q = q_ahead ? q_next : madgwick_update(q, w, f, s.madgwick.beta, dt);  // eq. (26)
      if (q_ahead && k + 1 < n)
        q_next = madgwick_update(q, imu[k + 1].b_omega - b_gyro, imu[k + 1].b_f - b_accel, s.madgwick.beta, dt);
      C_new = quat_to_C_nb(q);  // eq. (25)
    } else {
      C_new = rotation_update(nav.C_nb, w, dt);  // eq. (5)
    }
    const Vec3 n_f = integrate_step(nav, C_new, f, dt, s.gravity);  // eqs. (6)-(8), trapezoid
    if (s.fault.velocity_bias != 0.0) nav.n_pos.x() += s.fault.velocity_bias * dt;  // an injected fault only
    ekf.predict(transition_blocks<L>(n_f, nav.C_nb, dt), q_diag);  // blockwise F P F^T
    if (s.smoother_rts) log[k] = StepLog<L>{C_nb_to_quat(nav.C_nb), n_f, dt, StanceResidual<L>::Zero()};

    if (diag.stance[k]) {
      StanceResidual<L> z;  // H selects states: the update works on sub-blocks of P
      if constexpr (L::kHasBiases)
        z << nav.n_vel, w;
      else
        z = nav.n_vel;
      if (s.smoother_rts) log[k].z = z;
      const auto correct = [&](const VecN<L::kSize>& dx) {  // eq. (17); the error state is 0 again
        nav.C_nb = attitude_correction(nav.C_nb, dx.template segment<3>(L::kAtt));
        nav.n_vel -= dx.template segment<3>(L::kVel);
        nav.n_pos -= dx.template segment<3>(L::kPos);
        if constexpr (L::kHasBiases) {
          b_gyro += dx.template segment<3>(L::kGyroBias);
          b_accel += dx.template segment<3>(L::kAccelBias);
        }
      };
      correct(ekf.update(stance_measurement<L>(z, s)));
      ++diag.updates;
      if (s.floor_level) {  // then the level floor, a second update on the corrected state
        if (std::isnan(floor_height)) {
          floor_height = nav.n_pos.z();  // the first stance defines the floor
        } else {
          const double z_floor = nav.n_pos.z() - floor_height;
          if (s.smoother_rts) log[k].z_floor = z_floor;
          correct(ekf.update(level_floor_selection<L>(z_floor, s.sigma_floor)));
        }
      }
      if (orientation == Orientation::kMadgwick && s.madgwick.feedback) q = C_nb_to_quat(nav.C_nb);
    }
    if (!nav.n_pos.allFinite() || !nav.n_vel.allFinite()) {
      diag.failure = "diverged: non-finite state at sample " + std::to_string(k);
      out.n_pos.resize(k);
      return out;
    }
    out.n_pos[k] = nav.n_pos;
    diag.n_vel[k] = nav.n_vel;
    diag.P_trace[k] = ekf.P.trace();
    if (s.smoother_rts) rts.store(k, ekf.P);
    if constexpr (L::kHasBiases) {
      diag.b_gyro[k] = b_gyro;
      diag.b_accel[k] = b_accel;
    }
  }
  if (diag.updates == 0) diag.failure = "no zero-velocity update: the detector never found the foot at rest";
  out.C_nb_final = nav.C_nb;  // the last smoothed state is the filtered one
  if (s.smoother_rts && diag.failure.empty()) rts_smooth<L>(out, log, rts, s);
  return out;
}

}  // namespace

RunResult run_iez(const RunInput& in, const IezSettings& given, int states, Orientation orientation) {
  IezSettings s = given;  // durations in seconds become samples at the nominal rate
  if (s.alignment_s > 0.0) s.alignment.samples = samples_in(s.alignment_s, s.dt);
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
