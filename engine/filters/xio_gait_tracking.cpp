// Stage B of docs/methods/xio-gait-tracking.md (s8-s12) in binary64, in the script's order of operations;
// compiled with -ffp-contract=off like stage A (s1: no FMA anywhere).
#include "engine/filters/xio_gait_tracking.hpp"

#include <cmath>

namespace pdr::engine {

std::vector<std::uint8_t> xio_moving(const std::vector<Vec3>& n_acc_mps2, std::size_t margin) {
  constexpr double kThreshold = 3.0;  // m/s^2, strict (s8)
  const std::size_t n = n_acc_mps2.size(), M = margin;
  std::vector<std::uint8_t> mov(n, 0);
  for (std::size_t i = 0; i < n; ++i) mov[i] = n_acc_mps2[i].norm() > kThreshold ? 1 : 0;
  if (n <= M) return mov;  // neither pass has a sample to visit
  // Pass 1, forward in place, i = 0 .. N-M-1: OR of mov[i .. i+M-1] (still raw values there).
  for (std::size_t i = 0; i + M < n; ++i)
    for (std::size_t j = i; j < i + M; ++j) mov[i] = mov[i] | mov[j];
  // Pass 2, backward in place, i = N-1 down to M+1: OR of mov[i-M .. i-1], leaving out i itself
  // (still pass-1 values there); i <= M is not visited, which makes the start-up echo run.
  for (std::size_t i = n - 1; i >= M + 1; --i) {
    std::uint8_t any = 0;
    for (std::size_t j = i - M; j < i; ++j) any = any | mov[j];
    mov[i] = any;
  }
  return mov;
}

std::vector<MovingPeriod> xio_moving_periods(const std::vector<std::uint8_t>& moving) {
  std::vector<MovingPeriod> out;
  const std::size_t n = moving.size();
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t start = kNone;
  for (std::size_t i = 0; i + 1 < n; ++i) {  // d[N-1] = 0 (the appended copy) never matches
    const int d = static_cast<int>(moving[i + 1]) - static_cast<int>(moving[i]);
    if (start == kNone) {
      if (d == 1) start = i;  // a run moving at sample 0 has no start: its fall is ignored
    } else if (d == -1) {
      out.push_back({start, i});
      start = kNone;
    }
  }
  return out;
}

XioTrace xio_gait_tracking(const XioInput& in, const std::vector<double>& dt_s, unsigned sample_rate_hz) {
  XioTrace tr;
  const std::size_t n = in.t_s.size();
  tr.dt_s = dt_s;
  std::vector<float> dtf(n);
  for (std::size_t i = 0; i < n; ++i) dtf[i] = static_cast<float>(dt_s[i]);  // s3
  tr.fusion = run_fusion(in.gyro_dps, in.accel_g, dtf, sample_rate_hz);

  std::vector<Vec3> acc(n);  // s7: the float product widened to double
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      acc[i][static_cast<Eigen::Index>(k)] = static_cast<double>(tr.fusion.n_acc_mps2[i][k]);
  const auto margin = static_cast<std::size_t>(0.1 * static_cast<double>(sample_rate_hz));  // int(0.1 fs) = 40
  tr.moving = xio_moving(acc, margin);

  tr.n_vel_raw.assign(n, Vec3::Zero());  // s9: zero outside moving samples, v[-1] = 0
  for (std::size_t i = 0; i < n; ++i) {
    if (!tr.moving[i]) continue;
    const Vec3 prev = i == 0 ? Vec3::Zero() : tr.n_vel_raw[i - 1];
    for (Eigen::Index k = 0; k < 3; ++k) tr.n_vel_raw[i][k] = prev[k] + (dt_s[i] * acc[i][k]);
  }

  tr.periods = xio_moving_periods(tr.moving);
  tr.n_vel = tr.n_vel_raw;
  const auto& t = in.t_s;
  for (const auto& p : tr.periods) {  // s11: numpy.interp over the timestamps, both ends included
    for (Eigen::Index k = 0; k < 3; ++k) {
      const double vs = tr.n_vel_raw[p.start][k], ve = tr.n_vel_raw[p.stop][k];
      const double slope = (ve - vs) / (t[p.stop] - t[p.start]);
      for (std::size_t i = p.start; i <= p.stop; ++i) {
        const double drift = t[i] == t[p.stop] ? ve : (slope * (t[i] - t[p.start])) + vs;
        tr.n_vel[i][k] = tr.n_vel_raw[i][k] - drift;
      }
    }
  }

  tr.n_pos.assign(n, Vec3::Zero());  // s12: rectangle rule with the same sample's dt, p[-1] = 0
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 prev = i == 0 ? Vec3::Zero() : tr.n_pos[i - 1];
    for (Eigen::Index k = 0; k < 3; ++k) tr.n_pos[i][k] = prev[k] + (dt_s[i] * tr.n_vel[i][k]);
  }
  return tr;
}

}  // namespace pdr::engine
