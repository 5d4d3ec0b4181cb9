#include "engine/iez_filter.hpp"

#include <cmath>
#include <string>

#include "engine/error_state.hpp"
#include "engine/measurements.hpp"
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
  double dt = s.dt;  // per step from the timestamps when s.time.use_timestamps (time_step.hpp)
  VecN<L::kSize> q_diag = process_noise<L>(s, dt);
  const TimeSteps steps = s.time.use_timestamps ? compute_time_steps(imu, s.dt, s.time) : TimeSteps{};
  if (!steps.report.failure.empty()) {
    diag.failure = steps.report.failure;
    return out;
  }

  out.n_pos.resize(n);
  out.n_pos[0] = nav.n_pos;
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
    if (s.time.use_timestamps && steps.dt[k] != dt) {
      dt = steps.dt[k];
      q_diag = process_noise<L>(s, dt);
    }
    if (dt == 0.0) {  // a dropped sample (time_step.hpp): the state carries over unchanged
      out.n_pos[k] = nav.n_pos;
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
    ekf.predict(transition_blocks<L>(n_f, nav.C_nb, dt), q_diag);  // blockwise F P F^T

    if (diag.stance[k]) {
      VecN<L::kSize> dx;  // H selects states: the update works on sub-blocks of P
      if constexpr (L::kHasBiases)
        dx = ekf.update(zupt_zaru_selection<L>(nav.n_vel, w, s.sigma_zupt, s.sigma_zaru));
      else
        dx = ekf.update(zupt_selection<L>(nav.n_vel, s.sigma_zupt));
      ++diag.updates;
      nav.C_nb = attitude_correction(nav.C_nb, dx.template segment<3>(L::kAtt));
      nav.n_vel -= dx.template segment<3>(L::kVel);
      nav.n_pos -= dx.template segment<3>(L::kPos);
      if constexpr (L::kHasBiases) {
        b_gyro += dx.template segment<3>(L::kGyroBias);
        b_accel += dx.template segment<3>(L::kAccelBias);
      }
      if (orientation == Orientation::kMadgwick && s.madgwick.feedback) q = C_nb_to_quat(nav.C_nb);
    }
    if (!nav.n_pos.allFinite() || !nav.n_vel.allFinite()) {
      diag.failure = "diverged: non-finite state at sample " + std::to_string(k);
      out.n_pos.resize(k);
      return out;
    }
    out.n_pos[k] = nav.n_pos;
    diag.P_trace[k] = ekf.P.trace();
    if constexpr (L::kHasBiases) {
      diag.b_gyro[k] = b_gyro;
      diag.b_accel[k] = b_accel;
    }
  }
  if (diag.updates == 0) diag.failure = "no zero-velocity update: the detector never found the foot at rest";
  out.C_nb_final = nav.C_nb;
  return out;
}

}  // namespace

RunResult run_iez(const RunInput& in, const IezSettings& given, int states, Orientation orientation) {
  IezSettings s = given;  // durations in seconds become samples at the nominal rate
  if (s.alignment_s > 0.0) s.alignment.samples = samples_in(s.alignment_s, s.dt);
  if (states == 15) return run_layout<ErrorState15>(in, s, orientation);
  return run_layout<ErrorState9>(in, s, orientation);
}

}  // namespace pdr::engine
