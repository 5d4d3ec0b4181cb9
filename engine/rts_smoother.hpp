#pragma once
// Fixed-interval Rauch-Tung-Striebel smoother for a closed-loop error-state EKF (Rauch, Tung and
// Striebel, "Maximum likelihood estimates of linear dynamic systems", AIAA J. 3(8), 1965), in
// the inverse-free form of Bierman's modified Bryson-Frazier smoother (G. J. Bierman,
// "Factorization Methods for Discrete Sequential Estimation", 1977), which gives the same
// smoothed states without inverting P_{k+1|k}.
//
// Error-state form: after step k the nominal state carries the filter's estimate and the error
// e_k (estimate minus truth) has mean 0 and covariance P_k|k. Step k+1 propagates it (prior
// error e- = F_{k+1} e_k + w, covariance P_{k+1|k}) and applies corrections dx_j = K_j z_j of
// one or more sequential updates j (e_{k+1} = e- - sum_j dx_j). RTS's smoothed error
//   s_k = G_k (s_{k+1} + dx_{k+1}),  G_k = P_k|k F_{k+1}^T P_{k+1|k}^-1,  s_{n-1} = 0
// equals s_k = P_k|k mu_k with mu_k = F_{k+1}^T lambda_{k+1}, mu_{n-1} = 0, and
//   lambda_k = mu_k passed back through the updates of step k, last first:
//   lambda <- lambda - H_j^T K_j^T lambda + H_j^T S_j^-1 z_j   (C_j^T lambda + H_j^T S_j^-1 z_j).
// The smoothed state is the nominal state corrected by s_k, as the filter corrects by dx.
//
// Memory: the forward pass keeps only P_k|k every `segment` steps; the backward pass replays one
// segment at a time from its checkpoint (the caller's `replay` recomputes F, P_k|k and the
// updates' K, H, S^-1 z of a step with the filter's own arithmetic) and holds that segment's
// steps. With segment = ceil(sqrt(n)), for n = 1.44 M samples and N = 15 states: 1,200
// checkpoints of 1.8 kB and 1,200 replayed steps of 7.6 kB, about 11 MB in all. What the
// caller logs per sample to replay a step is its own (iez_filter.cpp: 120 bytes for 15 states).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>


#include "engine/ekf.hpp"

namespace pdr::engine {

inline constexpr int kRtsMaxRows = 8;  ///< rows of one measurement update the smoother can take

/// One update of a step, as the backward pass needs it: M <= kRtsMaxRows rows, the rest zero
/// (fixed size, so the backward products are small unrolled kernels, not general GEMM).
template <int N>
struct RtsUpdate {
  Eigen::Matrix<double, N, kRtsMaxRows> K = Eigen::Matrix<double, N, kRtsMaxRows>::Zero();  ///< gain P H^T S^-1
  Eigen::Matrix<double, kRtsMaxRows, N> H = Eigen::Matrix<double, kRtsMaxRows, N>::Zero();  ///< Jacobian
  VecN<kRtsMaxRows> Sinv_z = VecN<kRtsMaxRows>::Zero();                                    ///< S^-1 z
};

/// Inverse of a small symmetric positive definite S by Gauss-Jordan without pivoting (S = H P H^T
/// + R has a positive diagonal); plain loops, because Eigen's general inverse of a 6x6 goes
/// through blocked triangular solves that cost more than the whole smoothing step.
template <int M>
MatN<M> spd_inverse(MatN<M> S) {
  MatN<M> inv = MatN<M>::Identity();
  for (int c = 0; c < M; ++c) {
    const double d = 1.0 / S(c, c);
    S.row(c) *= d;
    inv.row(c) *= d;
    for (int r = 0; r < M; ++r) {
      if (r == c) continue;
      const double f = S(r, c);
      S.row(r) -= f * S.row(c);
      inv.row(r) -= f * inv.row(c);
    }
  }
  return inv;
}

/// The record of z = H dx + noise(r_diag) given PHt = P H^T of the covariance P it saw.
template <int N, int M>
RtsUpdate<N> rts_update_from(const Eigen::Matrix<double, N, M>& PHt, const Eigen::Matrix<double, M, N>& H,
                             const VecN<M>& r_diag, const VecN<M>& z) {
  static_assert(M <= kRtsMaxRows, "raise kRtsMaxRows");
  MatN<M> S = H.lazyProduct(PHt);  // small products coefficient-wise, not through GEMM
  S.diagonal() += r_diag;
  const MatN<M> S_inv = spd_inverse<M>(S);
  RtsUpdate<N> u;
  u.K.template leftCols<M>() = PHt.lazyProduct(S_inv);
  u.H.template topRows<M>() = H;
  u.Sinv_z.template head<M>() = S_inv * z;
  return u;
}

/// A dense measurement z = H dx + noise applied to P_before.
template <int N, int M>
RtsUpdate<N> rts_update(const MatN<N>& P_before, const Eigen::Matrix<double, M, N>& H, const VecN<M>& r_diag,
                        const VecN<M>& z) {
  return rts_update_from<N, M>(P_before * H.transpose(), H, r_diag, z);
}

/// A selection measurement (ekf.hpp): P H^T is a choice of P's columns.
template <int N, int M>
RtsUpdate<N> rts_update(const MatN<N>& P_before, const SelectionMeasurement<N, M>& m) {
  Eigen::Matrix<double, N, M> PHt;
  for (int j = 0; j < M; ++j) PHt.col(j) = P_before.col(m.index[static_cast<std::size_t>(j)]);
  return rts_update_from<N, M>(PHt, m.H(), m.r_diag, m.z);
}

/// One forward step k-1 -> k as the filter computed it.
template <int N>
struct RtsStep {
  MatN<N> F = MatN<N>::Identity();  ///< transition of the error state into k
  MatN<N> P_post = MatN<N>::Zero(); ///< P_k|k
  std::array<RtsUpdate<N>, 2> updates{};
  int n_updates = 0;                ///< sequential updates at k, in the order applied

  void add(const RtsUpdate<N>& u) { updates[static_cast<std::size_t>(n_updates++)] = u; }
};

template <int N>
class RtsSmoother {
 public:
  /// n = number of samples (states 0 .. n-1); segment = 0 picks ceil(sqrt(n)).
  explicit RtsSmoother(std::size_t n, std::size_t segment = 0)
      : n_(n),
        segment_(segment > 0 ? segment
                             : std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n)))))) {
    checkpoints_.resize(n_ == 0 ? 0 : (n_ - 1) / segment_ + 1);
  }

  /// Forward pass: call with P_k|k after every step k = 0 .. n-1 (keeps the checkpoints).
  void store(std::size_t k, const MatN<N>& P_post) {
    if (k % segment_ == 0) checkpoints_[k / segment_] = P_post;
  }

  /// Backward pass. replay(k, P_{k-1|k-1}, RtsStep<N>& step) recomputes forward step k (the
  /// same arithmetic as the filter, so the same P); apply(k, s_k) receives the smoothed error of
  /// every sample, from n-1 down to 0, to correct the caller's trajectory in place.
  template <class Replay, class Apply>
  void smooth(Replay&& replay, Apply&& apply) const {
    if (n_ == 0) return;
    VecN<N> mu = VecN<N>::Zero();  // mu_{n-1} = 0: the last smoothed state is the filtered one
    apply(n_ - 1, VecN<N>::Zero().eval());
    std::vector<RtsStep<N>> steps;  // steps[j] = step k0 + j; steps[0] holds only P_k0|k0
    for (std::size_t seg = checkpoints_.size(); seg-- > 0;) {
      const std::size_t k0 = seg * segment_;
      const std::size_t k1 = std::min(k0 + segment_, n_ - 1);
      if (k1 <= k0) continue;  // the last checkpoint sits on sample n-1: nothing to replay
      steps.resize(k1 - k0 + 1);
      steps[0].P_post = checkpoints_[seg];
      for (std::size_t k = k0 + 1; k <= k1; ++k) {
        steps[k - k0].n_updates = 0;
        replay(k, steps[k - k0 - 1].P_post, steps[k - k0]);
      }
      for (std::size_t k = k1; k-- > k0;) {
        const RtsStep<N>& next = steps[k + 1 - k0];
        mu = next.F.transpose() * adjoint(next, mu);  // mu_k = F_{k+1}^T lambda_{k+1}
        apply(k, (steps[k - k0].P_post * mu).eval());  // s_k = P_k|k mu_k
      }
    }
  }

  std::size_t segment() const { return segment_; }

 private:
  /// lambda_k from mu_k through step k's updates, last first.
  static VecN<N> adjoint(const RtsStep<N>& step, VecN<N> lambda) {
    for (int j = step.n_updates; j-- > 0;) {
      const auto& u = step.updates[static_cast<std::size_t>(j)];
      lambda += u.H.transpose() * (u.Sinv_z - u.K.transpose() * lambda);
    }
    return lambda;
  }

  std::size_t n_, segment_;
  std::vector<MatN<N>> checkpoints_;
};

}  // namespace pdr::engine
