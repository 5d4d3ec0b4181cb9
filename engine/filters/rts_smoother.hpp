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
//   lambda <- lambda - H_j^T K_j^T lambda + H_j^T S_j^-1 z_j   (C_j^T lambda + H_j^T S_j^-1 z_j),
// with the filter's own factors of S_j (RtsUpdate).
// The smoothed state is the nominal state corrected by s_k, as the filter corrects by dx.
//
// Memory: the forward pass keeps only P_k|k every `segment` steps; the backward pass replays one
// segment at a time from its checkpoint (the caller's `replay` recomputes F, P_k|k and the
// updates' factors of a step with the filter's own arithmetic) and holds that segment's
// steps (5.9 kB each for N = 15). With segment = ceil(sqrt(n)), for n = 1.44 M samples and N = 15
// states: 1,200 checkpoints of 1.8 kB and 1,200 replayed steps, about 9 MB in all. What else the
// caller keeps to replay a step is its own (iez_filter.cpp: its nominal state per checkpoint).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/filters/ekf.hpp"

namespace pdr::engine {

inline constexpr int kRtsMaxRows = 6;  ///< rows of one measurement update the smoother can take

/// One selection update of a step as the backward pass needs it, in the factors the filter's
/// update computed (ekf.hpp SelectionFactors: S = L D L^T, K = V^T L^-1): M <= kRtsMaxRows
/// rows, the rest unused. The adjoint step C^T lambda + H^T S^-1 z with C = I - K H is
///   lambda += H^T L^-T (D^-1 y - V lambda),
/// two small products and a unit-triangular back substitution: no inverse, no K.
template <int N>
struct RtsUpdate {
  Eigen::Matrix<double, N, kRtsMaxRows> Vt;              ///< V^T = (L^-1 H P)^T D^-1
  MatN<kRtsMaxRows> L;                                   ///< unit lower triangular
  VecN<kRtsMaxRows> Dinv_y = VecN<kRtsMaxRows>::Zero();  ///< D^-1 L^-1 z (rows past `rows` stay 0: copied, never used)
  std::array<int, kRtsMaxRows> index{};                  ///< H = rows `index` of the identity
  int rows = 0;

  template <int M>
  void set(const SelectionMeasurement<N, M>& m, const SelectionFactors<N, M>& f) {
    static_assert(M <= kRtsMaxRows, "raise kRtsMaxRows");
    rows = M;
    Vt.template leftCols<M>() = f.Vt;
    L.template topLeftCorner<M, M>() = f.L;
    Dinv_y.template head<M>() = f.y.cwiseQuotient(f.D);
    for (int i = 0; i < M; ++i) index[static_cast<std::size_t>(i)] = m.index[static_cast<std::size_t>(i)];
  }

  /// lambda_before = C^T lambda_after + H^T S^-1 z.
  void adjoint(VecN<N>& lambda) const {
    VecN<kRtsMaxRows> u = Dinv_y;
    for (int i = 0; i < rows; ++i) u(i) -= Vt.col(i).dot(lambda);
    for (int i = rows; i-- > 0;)  // solve L^T w = u in place
      for (int j = i + 1; j < rows; ++j) u(i) -= L(j, i) * u(j);
    for (int i = 0; i < rows; ++i) lambda(index[static_cast<std::size_t>(i)]) += u(i);
  }
};

/// One forward step k-1 -> k as the filter computed it.
template <int N>
struct RtsStep {
  MatN<N> F = MatN<N>::Identity();   ///< transition of the error state into k
  MatN<N> P_post = MatN<N>::Zero();  ///< P_k|k
  std::array<RtsUpdate<N>, 2> updates;
  int n_updates = 0;  ///< sequential updates at k, in the order applied

  /// The record of the next update, filled by the filter's update (ekf.hpp) through its factors.
  template <int M>
  void add(const SelectionMeasurement<N, M>& m, const SelectionFactors<N, M>& f) {
    updates[static_cast<std::size_t>(n_updates++)].set(m, f);
  }
};

template <int N>
class RtsSmoother {
 public:
  /// n = number of samples (states 0 .. n-1); segment = 0 picks ceil(sqrt(n)).
  explicit RtsSmoother(std::size_t n, std::size_t segment = 0)
      : n_(n),
        segment_(segment > 0 ? segment
                             : std::max<std::size_t>(
                                   1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n)))))) {
    checkpoints_.resize(n_ == 0 ? 0 : (n_ - 1) / segment_ + 1);
    steps_.resize(n_ == 0 ? 0 : std::min(segment_, n_ - 1) + 1);
  }

  /// Forward pass: call with P_k|k after every step k = 0 .. n-1 (keeps the checkpoints).
  void store(std::size_t k, const MatN<N>& P_post) {
    if (k % segment_ == 0) checkpoints_[k / segment_] = P_post;
  }

  /// Backward pass. replay(k, P_{k-1|k-1}, RtsStep<N>& step) recomputes forward step k (the
  /// same arithmetic as the filter, so the same P); apply(k, s_k) receives the smoothed error of
  /// every sample, from n-1 down to 0, to correct the caller's trajectory in place.
  template <class Replay, class Apply>
  void smooth(Replay&& replay, Apply&& apply) {
    if (n_ == 0) return;
    VecN<N> mu = VecN<N>::Zero();  // mu_{n-1} = 0: the last smoothed state is the filtered one
    apply(n_ - 1, VecN<N>::Zero().eval());
    auto& steps = steps_;  // steps[j] = step k0 + j; steps[0] holds only P_k0|k0
    for (std::size_t seg = checkpoints_.size(); seg-- > 0;) {
      const std::size_t k0 = seg * segment_;
      const std::size_t k1 = std::min(k0 + segment_, n_ - 1);
      if (k1 <= k0) continue;  // the last checkpoint sits on sample n-1: nothing to replay
      steps[0].P_post = checkpoints_[seg];
      for (std::size_t k = k0 + 1; k <= k1; ++k) {
        steps[k - k0].n_updates = 0;
        replay(k, steps[k - k0 - 1].P_post, steps[k - k0]);
      }
      for (std::size_t k = k1; k-- > k0;) {
        const RtsStep<N>& next = steps[k + 1 - k0];
        mu = next.F.transpose().lazyProduct(adjoint(next, mu)).eval();  // mu_k = F_{k+1}^T lambda_{k+1}
        apply(k, steps[k - k0].P_post.lazyProduct(mu).eval());          // s_k = P_k|k mu_k
      }
    }
  }

  std::size_t segment() const { return segment_; }

 private:
  /// lambda_k from mu_k through step k's updates, last first.
  static VecN<N> adjoint(const RtsStep<N>& step, VecN<N> lambda) {
    for (int j = step.n_updates; j-- > 0;) step.updates[static_cast<std::size_t>(j)].adjoint(lambda);
    return lambda;
  }

  std::size_t n_, segment_;
  std::vector<MatN<N>> checkpoints_;
  // One segment's replayed steps, allocated with the checkpoints: all of the smoother's memory is
  // taken before the caller's outputs and given back below them, so freeing it does not shrink
  // the heap that the next run then faults in again (1,300 page faults of about 9 us per run of
  // the x-io long walk on the development VM, a third of the smoothed run).
  std::vector<RtsStep<N>> steps_;
};

}  // namespace pdr::engine
