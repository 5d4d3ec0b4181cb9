#pragma once
// Fixed-interval Rauch-Tung-Striebel smoother for a closed-loop error-state EKF (Rauch, Tung and
// Striebel, "Maximum likelihood estimates of linear dynamic systems", AIAA J. 3(8), 1965), in
// the error-state form: after each step the nominal state x_k carries the filter's estimate and
// the error e_k = x_k - truth has mean 0 and covariance P_k|k. Step k+1 propagates x_k to the
// prior x-_{k+1} (error e- = F_{k+1} e_k + w, covariance P_{k+1|k}) and corrects it by dx_{k+1}
// (x_{k+1} = x-_{k+1} - dx, so e- = e_{k+1} + dx). The smoothed error s_k = E[e_k | all data]:
//   s_{n-1} = 0,   s_k = G_k (s_{k+1} + dx_{k+1}),   G_k = P_k|k F_{k+1}^T P_{k+1|k}^-1,
// and the smoothed state is x_k corrected by s_k (as the filter corrects by dx).
//
// Memory: the forward pass keeps only P_k|k every `segment` steps (N^2 doubles each); the
// backward pass replays one segment at a time from its checkpoint (the caller's `replay`
// recomputes F, the prior and posterior covariance and dx of one step) and holds that segment's
// F, P_k|k, P_{k+1|k} and dx: (3 N^2 + N) doubles per segment step. With segment = sqrt(n)
// both parts grow as sqrt(n); for n = 1.44 M and N = 15 about 9 MB in total. What the caller
// logs per sample to replay a step is its own business (iez_filter.cpp: 120 bytes for 15 states).
#include <Eigen/Cholesky>
#include <cmath>
#include <cstddef>
#include <vector>

#include "engine/ekf.hpp"

namespace pdr::engine {

/// One forward step k-1 -> k as the filter computed it.
template <int N>
struct RtsStep {
  MatN<N> F = MatN<N>::Identity();        ///< transition of the error state into k
  MatN<N> P_prior = MatN<N>::Zero();      ///< P_k|k-1
  MatN<N> P_post = MatN<N>::Zero();       ///< P_k|k
  VecN<N> dx = VecN<N>::Zero();           ///< correction applied at k (0 without an update)
};

template <int N>
class RtsSmoother {
 public:
  /// n = number of samples (states 0 .. n-1); segment = 0 picks ceil(sqrt(n)).
  explicit RtsSmoother(std::size_t n, std::size_t segment = 0)
      : n_(n), segment_(segment > 0 ? segment : std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n)))))) {
    checkpoints_.resize(n_ == 0 ? 0 : (n_ - 1) / segment_ + 1);
  }

  /// Forward pass: call with P_k|k after every step k = 0 .. n-1 (keeps the checkpoints).
  void store(std::size_t k, const MatN<N>& P_post) {
    if (k % segment_ == 0) checkpoints_[k / segment_] = P_post;
  }

  /// Backward pass. replay(k, P_{k-1|k-1}) -> RtsStep<N> recomputes forward step k (the same
  /// arithmetic as the filter, so the same P and dx); apply(k, s_k) receives the smoothed error
  /// of every sample, from n-1 down to 0, to correct the caller's trajectory in place.
  template <class Replay, class Apply>
  void smooth(Replay&& replay, Apply&& apply) const {
    if (n_ == 0) return;
    VecN<N> s = VecN<N>::Zero();
    apply(n_ - 1, s);
    std::vector<RtsStep<N>> steps;  // steps[j] = step k0 + j; steps[0] holds only P_post = P_k0|k0
    for (std::size_t seg = checkpoints_.size(); seg-- > 0;) {
      const std::size_t k0 = seg * segment_;
      const std::size_t k1 = std::min(k0 + segment_, n_ - 1);
      if (k1 <= k0) continue;  // the last checkpoint sits on sample n-1: nothing to replay
      steps.resize(k1 - k0 + 1);
      steps[0].P_post = checkpoints_[seg];
      for (std::size_t k = k0 + 1; k <= k1; ++k) steps[k - k0] = replay(k, steps[k - k0 - 1].P_post);
      for (std::size_t k = k1; k-- > k0;) {
        const RtsStep<N>& next = steps[k + 1 - k0];
        s = gain_times(steps[k - k0].P_post, next, s + next.dx);
        apply(k, s);
      }
    }
  }

  /// G v = P_k|k F^T P_{k+1|k}^-1 v. LDLT takes a pseudo-inverse on zero pivots: a prior
  /// that is singular (the 9-state filter starts with P = 0) has the same null space in P F^T.
  static VecN<N> gain_times(const MatN<N>& P_post, const RtsStep<N>& next, const VecN<N>& v) {
    const VecN<N> u = next.P_prior.ldlt().solve(v);
    return P_post * (next.F.transpose() * u);
  }

  std::size_t segment() const { return segment_; }

 private:
  std::size_t n_, segment_;
  std::vector<MatN<N>> checkpoints_;
};

}  // namespace pdr::engine
