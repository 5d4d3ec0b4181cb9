#include "engine/filters/pyshoe_ins.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "engine/filters/rts_smoother.hpp"

namespace pdr::engine {

namespace {
using Mat9 = Eigen::Matrix<double, kPyStates, kPyStates>;
using Vec9 = Eigen::Matrix<double, kPyStates, 1>;
using Mat4 = Eigen::Matrix4d;
using Mat93 = Eigen::Matrix<double, kPyStates, 3>;

/// s3: the symmetric K / 3 of Bar-Itzhack's method (both triangles filled, each of the ten
/// distinct entries divided once).
Mat4 bar_itzhack(const Mat3& M) {
  Mat4 K;
  K(0, 0) = (M(0, 0) - M(1, 1) - M(2, 2)) / 3.0;
  K(1, 1) = (M(1, 1) - M(0, 0) - M(2, 2)) / 3.0;
  K(2, 2) = (M(2, 2) - M(0, 0) - M(1, 1)) / 3.0;
  K(3, 3) = (M(0, 0) + M(1, 1) + M(2, 2)) / 3.0;
  K(1, 0) = K(0, 1) = (M(0, 1) + M(1, 0)) / 3.0;
  K(2, 0) = K(0, 2) = (M(0, 2) + M(2, 0)) / 3.0;
  K(2, 1) = K(1, 2) = (M(1, 2) + M(2, 1)) / 3.0;
  K(3, 0) = K(0, 3) = (M(2, 1) - M(1, 2)) / 3.0;
  K(3, 1) = K(1, 3) = (M(0, 2) - M(2, 0)) / 3.0;
  K(3, 2) = K(2, 3) = (M(1, 0) - M(0, 1)) / 3.0;
  return K;
}

/// P = (P + P^T) / 2 in place, entry by entry (the same arithmetic, no temporary). Scalar on
/// purpose: vectorised, its 16-byte loads of entries the update has just stored one by one miss
/// store forwarding (perf: 8 % of the run stalled there).
void symmetrize(Mat9& P) {
  for (int j = 1; j < kPyStates; ++j)
    for (int i = 0; i < j; ++i) {
      P(i, j) = P(j, i) = 0.5 * (P(i, j) + P(j, i));
      asm volatile("" ::: "memory");  // a compiler barrier: keeps the loop scalar (GCC and clang)
    }
}

/// s4.4 on a symmetric P: P = F P F^T + G Q G^T, then (P + P^T) / 2, with F = I + dt E_pv -
/// S E_va, S = skew(a), a = dt R_p f. Worked on the upper 3x3 blocks only and mirrored (the
/// lower ones equal their transposes up to summation order, which the symmetrisation averages
/// away). G Q G^T is dt^2 blockdiag(sa^2 R R^T, sg^2 R R^T) with R R^T = I to rounding (R from
/// a quaternion by s3). Products with S skip its zero diagonal: each entry is the sum of the
/// same two nonzero products a full 3x3 product adds to an exact zero, so the bits are the same.
void propagate(Mat9& P, const Vec3& a, double dt, double q_accel, double q_gyro) {
  double* const p = P.data();  // column-major 9 x 9
  const auto at = [p](int r, int c) -> double& { return p[r + kPyStates * c]; };
  double X00[3][3], X01[3][3], X02[3][3], X11[3][3], X12[3][3];
  // rows of F P (position rows gain dt x velocity rows; velocity rows lose S x attitude rows)
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      X00[r][c] = at(r, c) + dt * at(c, 3 + r);          // A + dt B^T
      X01[r][c] = at(r, 3 + c) + dt * at(3 + r, 3 + c);  // B + dt D
      X02[r][c] = at(r, 6 + c) + dt * at(3 + r, 6 + c);  // C + dt E
    }
  for (int c = 0; c < 3; ++c) {
    const double e0 = at(3 + c, 6), e1 = at(3 + c, 7), e2 = at(3 + c, 8);  // row c of E: column c of E^T
    X11[0][c] = at(3, 3 + c) - (-a(2) * e1 + a(1) * e2);                   // D - S E^T
    X11[1][c] = at(4, 3 + c) - (a(2) * e0 - a(0) * e2);
    X11[2][c] = at(5, 3 + c) - (-a(1) * e0 + a(0) * e1);
    const double f0 = at(6, 6 + c), f1 = at(7, 6 + c), f2 = at(8, 6 + c);  // column c of Fa
    X12[0][c] = at(3, 6 + c) - (-a(2) * f1 + a(1) * f2);                   // E - S Fa
    X12[1][c] = at(4, 6 + c) - (a(2) * f0 - a(0) * f2);
    X12[2][c] = at(5, 6 + c) - (-a(1) * f0 + a(0) * f1);
  }
  // columns of (F P) F^T: M S^T has row r of M times row c of S
  double pp[3][3], pv[3][3], vv[3][3];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pp[r][c] = X00[r][c] + dt * X01[r][c];
    pv[r][0] = X01[r][0] - (X02[r][1] * -a(2) + X02[r][2] * a(1));
    pv[r][1] = X01[r][1] - (X02[r][0] * a(2) + X02[r][2] * -a(0));
    pv[r][2] = X01[r][2] - (X02[r][0] * -a(1) + X02[r][1] * a(0));
    vv[r][0] = X11[r][0] - (X12[r][1] * -a(2) + X12[r][2] * a(1));
    vv[r][1] = X11[r][1] - (X12[r][0] * a(2) + X12[r][2] * -a(0));
    vv[r][2] = X11[r][2] - (X12[r][0] * -a(1) + X12[r][1] * a(0));
    vv[r][r] += q_accel;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      at(r, c) = 0.5 * (pp[r][c] + pp[c][r]);
      at(3 + r, 3 + c) = 0.5 * (vv[r][c] + vv[c][r]);
      at(r, 3 + c) = at(3 + c, r) = pv[r][c];
      at(r, 6 + c) = at(6 + c, r) = X02[r][c];
      at(3 + r, 6 + c) = at(6 + c, 3 + r) = X12[r][c];
    }
  for (int r = 0; r < 3; ++r) at(6 + r, 6 + r) += q_gyro;  // the attitude block keeps its own symmetry
}

/// s4.5 on P: K = P H^T (P_vv + R)^-1 with H selecting the velocity, then P = (I - K H) P and
/// (P + P^T) / 2. Returns K (dx = K z is the caller's).
Mat93 zupt_covariance_update(Mat9& P, const Mat3& R_zupt) {
  const Mat3 S_inn = P.block<3, 3>(kPyVel, kPyVel) + R_zupt;
  const Mat93 K = P.middleCols<3>(kPyVel) * S_inn.inverse();
  const Eigen::Matrix<double, 3, kPyStates> HP = P.middleRows<3>(kPyVel);
  P.noalias() -= K.lazyProduct(HP);  // coefficient-wise: Eigen would take its GEMM path at this size
  symmetrize(P);
  return K;
}

/// What the RTS replay needs of forward step k (48 bytes): R(q[k-1]) f_k, which fixes F_k, and
/// the ZUPT residual -v at a stance sample (the step's dt, Q and R are the settings').
struct PyshoeStepLog {
  Vec3 Rf = Vec3::Zero();
  Vec3 z = Vec3::Zero();
};

/// Checkpoint spacing: 64 replayed steps of 2.9 kB stay in cache; checkpoints cost 648 B / 64 =
/// 10 bytes per sample (as iez_filter.cpp's kRtsSegment).
constexpr std::size_t kPyshoeRtsSegment = 64;

/// Backward pass (rts_smoother.hpp). PyShoe's error is truth minus estimate for every state (it
/// corrects by pos += dx, vel += dx, R = (I + [dtheta]x) R), so the smoothed truth is the filtered
/// estimate plus the smoothed error s_k; n_pos, n_vel and C_nb are in the engine's frame (to_n).
void pyshoe_rts_smooth(RunResult& out, const std::vector<PyshoeStepLog>& log, const std::vector<std::uint8_t>& zv,
                       RtsSmoother<kPyStates>& rts, const PyshoeInsSettings& s, double q_accel, double q_gyro,
                       const Mat3& R_zupt) {
  const Eigen::DiagonalMatrix<double, 3> to_n(1.0, -1.0, -1.0);
  const double dt = s.dt;
  rts.smooth(
      [&](std::size_t k, const Mat9& P_prev, RtsStep<kPyStates>& st) {
        Mat9 P = P_prev;
        const Vec3 a = dt * log[k].Rf;
        propagate(P, a, dt, q_accel, q_gyro);  // the forward pass's arithmetic: the same P
        st.F.setIdentity();
        st.F.block<3, 3>(kPyPos, kPyVel).diagonal().setConstant(dt);
        st.F.block<3, 3>(kPyVel, kPyAtt) = -skew(a);
        if (zv[k]) {
          SelectionMeasurement<kPyStates, 3> m;
          m.index = {kPyVel, kPyVel + 1, kPyVel + 2};
          m.r_diag = R_zupt.diagonal();
          m.z = log[k].z;
          SelectionFactors<kPyStates, 3> factors;  // the smoother's record (its own factorisation of S)
          selection_factors(P, m, factors);
          st.add(m, factors);
          zupt_covariance_update(P, R_zupt);
        }
        st.P_post = P;
      },
      [&](std::size_t k, const Vec9& e) {
        out.n_pos[k] += to_n * e.segment<3>(kPyPos);
        out.diag.n_vel[k] += to_n * e.segment<3>(kPyVel);
        // R = Exp(s_att) R in its z-down frame; in the engine's Exp(to_n s_att) C_nb
        // (docs/methods/rts-smoother.md "The smoothed attitude").
        const Vec3 n_att = to_n * e.segment<3>(kPyAtt);
        const double angle = n_att.norm();
        if (angle > 0.0)
          out.diag.C_nb[k] = Eigen::AngleAxisd(angle, n_att / angle).toRotationMatrix() * out.diag.C_nb[k];
      });
}

/// v = (x, y, z, w) eigenvector -> q = (w, x, y, z) with w >= 0.
Vec4 to_quat(const Vec4& v) {
  Vec4 q(v(3), v(0), v(1), v(2));
  return q(0) < 0.0 ? Vec4(-q) : q;
}
}  // namespace

Mat3 pyshoe_quat_to_matrix(const Vec4& q) {
  const double w = q(0), x = q(1), y = q(2), z = q(3);
  const double n = w * w + x * x + y * y + z * z;
  if (n < 2.220446049250313e-16) return Mat3::Identity();
  const double s = 2.0 / n;
  const double X = x * s, Y = y * s, Z = z * s;
  const double wX = w * X, wY = w * Y, wZ = w * Z, xX = x * X, xY = x * Y, xZ = x * Z;
  const double yY = y * Y, yZ = y * Z, zZ = z * Z;
  Mat3 R;
  R << 1.0 - (yY + zZ), xY - wZ, xZ + wY,  //
      xY + wZ, 1.0 - (xX + zZ), yZ - wX,   //
      xZ - wY, yZ + wX, 1.0 - (xX + yY);
  return R;
}

Vec4 pyshoe_matrix_to_quat_eigen(const Mat3& M) {
  const Eigen::SelfAdjointEigenSolver<Mat4> es(bar_itzhack(M));
  return to_quat(es.eigenvectors().col(3));  // eigenvalues ascending: the last is the largest
}

Vec4 pyshoe_matrix_to_quat(const Mat3& M, const Vec4& hint) {
  // K/3 + I/3 has the wanted eigenvalue near 4/3 and the other three near 0 (within the
  // matrix's distance from orthogonality), so power iteration from a nearby quaternion
  // contracts the error by that ratio per step.
  Mat4 A = bar_itzhack(M);
  A.diagonal().array() += 1.0 / 3.0;
  Vec4 v(hint(1), hint(2), hint(3), hint(0));
  v.normalize();
  for (int it = 0; it < 40; ++it) {
    Vec4 next = A * v;
    next.normalize();
    const double change = (next - v).cwiseAbs().maxCoeff();
    v = next;
    if (change < 4e-16) return to_quat(v);
  }
  return pyshoe_matrix_to_quat_eigen(M);  // not converged (a badly non-orthogonal M)
}

RunResult run_pyshoe_ins(const ImuSeries& imu, const std::vector<std::uint8_t>& zv, const PyshoeInsSettings& s) {
  RunResult out;
  const std::size_t n = imu.size();
  const auto init = static_cast<std::size_t>(std::max(s.init_samples, 1));
  if (n < init || n < 2) {
    out.diag.failure = "too few samples: " + std::to_string(n) + ", the initialisation needs " + std::to_string(init);
    return out;
  }
  if (zv.size() != n) {
    out.diag.failure =
        "stance labels have " + std::to_string(zv.size()) + " values for " + std::to_string(n) + " samples";
    return out;
  }
  const double dt = s.dt, g = s.gravity;
  // s4.1: P0, Q (fixed, independent of the SHOE variances), R.
  Mat9 P = Mat9::Zero();
  P.diagonal().segment<6>(0).setConstant(1e-10);
  P.diagonal().segment<3>(kPyAtt).setConstant((0.1 * kPi / 180.0) * (0.1 * kPi / 180.0));
  const double q_accel = dt * dt * s.sigma_accel * s.sigma_accel;  // G Q G^T blocks: dt^2 R Q R^T
  const double q_gyro = dt * dt * s.sigma_gyro * s.sigma_gyro;
  const Mat3 R_zupt = Mat3::Identity() * (s.sigma_zupt * s.sigma_zupt);

  // s4.2: roll and pitch from the mean of the first samples, yaw 0.
  Vec3 m = Vec3::Zero();
  for (std::size_t k = 0; k < init; ++k) m += imu[k].b_f;
  m /= static_cast<double>(init);
  const double roll = std::atan2(-m.y(), -m.z());
  const double pitch = std::atan2(m.x(), std::sqrt(m.y() * m.y() + m.z() * m.z()));
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  Vec4 q(cp * cr, cp * sr, sp * cr, -sp * sr);

  Vec3 pos = Vec3::Zero(), vel = Vec3::Zero();
  Mat3 R_prev = pyshoe_quat_to_matrix(q);  // R(q[k-1]) for the covariance (keep)
  // The smoother's memory before the outputs (rts_smoother.hpp, steps_).
  std::vector<PyshoeStepLog> log(s.smoother_rts ? n : 0);
  RtsSmoother<kPyStates> rts(s.smoother_rts ? n : 0, kPyshoeRtsSegment);
  out.n_pos.resize(n);
  out.n_pos[0] = Vec3(0.0, -0.0, -0.0);
  out.diag.n_vel.resize(n);
  out.diag.n_vel[0] = Vec3(0.0, -0.0, -0.0);
  out.diag.C_nb.resize(n);
  out.diag.P_trace.resize(n);
  out.diag.P_trace[0] = P.trace();
  if (s.smoother_rts) rts.store(0, P);
  const Eigen::DiagonalMatrix<double, 3> to_n(1.0, -1.0, -1.0);  // z-down -> right-handed z-up
  out.diag.C_nb[0] = to_n * R_prev;
  Mat3 R_k = R_prev;
  for (std::size_t k = 1; k < n; ++k) {
    const Vec3& f = imu[k].b_f;
    const Vec3& w = imu[k].b_omega;
    // s4.3 quaternion: q[k] = (cos(a/2) I + sin(a/2)/|w| Omega(w)) q[k-1], a = dt |w|.
    const double wn = std::sqrt(w.x() * w.x() + w.y() * w.y() + w.z() * w.z());
    if (wn * dt != 0.0) {
      const double c = std::cos(dt * wn / 2.0), sw = std::sin(dt * wn / 2.0) / wn;
      const Vec4 Oq(-w.x() * q(1) - w.y() * q(2) - w.z() * q(3), w.x() * q(0) + w.z() * q(2) - w.y() * q(3),
                    w.y() * q(0) - w.z() * q(1) + w.x() * q(3), w.z() * q(0) + w.y() * q(1) - w.x() * q(2));
      q = c * q + sw * Oq;
    }
    R_k = pyshoe_quat_to_matrix(q);  // the new quaternion
    const Vec3 a_n = R_k * f + Vec3(0.0, 0.0, g);
    vel += dt * a_n;
    pos += dt * vel + 0.5 * dt * dt * a_n;  // keep: the updated velocity

    // s4.4 with R_p = R(q[k-1]): F = I + dt E_pv - dt skew(R_p f) E_va, blockwise.
    const Vec3 Rf = R_prev * f;  // evaluated first: Eigen folds dt * (R f) into (dt R) f, other bits
    propagate(P, dt * Rf, dt, q_accel, q_gyro);

    if (s.smoother_rts) log[k].Rf = Rf;
    if (zv[k]) {  // s4.5 ZUPT
      if (s.smoother_rts) log[k].z = -vel;
      const Mat93 K = zupt_covariance_update(P, R_zupt);
      const Vec9 dx = K * (-vel);
      pos += dx.segment<3>(kPyPos);
      vel += dx.segment<3>(kPyVel);
      const Mat3 R_new =
          (Mat3::Identity() + skew(dx.segment<3>(kPyAtt))) * R_k;  // keep: +, left, no re-orthogonalisation
      q = pyshoe_matrix_to_quat(R_new, q);
      R_prev = pyshoe_quat_to_matrix(q);
      ++out.diag.updates;
    } else {
      R_prev = R_k;
    }
    if (!pos.allFinite() || !vel.allFinite()) {
      out.diag.failure = "diverged: non-finite state at sample " + std::to_string(k);
      out.n_pos.resize(k);
      return out;
    }
    out.n_pos[k] = to_n * pos;
    out.diag.n_vel[k] = to_n * vel;
    out.diag.C_nb[k] = to_n * R_prev;  // R(q[k]) after the update, in either branch
    out.diag.P_trace[k] = P.trace();
    if (s.smoother_rts) rts.store(k, P);
  }
  if (out.diag.updates == 0) out.diag.failure = "no zero-velocity update: the detector never found the foot at rest";
  if (s.smoother_rts && out.ok()) {
    pyshoe_rts_smooth(out, log, zv, rts, s, q_accel, q_gyro, R_zupt);
    fail_if_not_finite(out, "the smoothed state");
  }
  return out;
}

}  // namespace pdr::engine
