#pragma once
// One error-state EKF step (predict, update), independent of what the states mean.
// Models supply F, Q and the measurements; the filter only does the algebra of
// paper eqs. (13)-(16) (with the "+Q"/"+R" of the reference; the paper prints "-").
// Two forms of each step: dense matrices, and the structure the IEZ models have (F = I plus a
// few 3x3 blocks, H = rows of the identity), which gives the same P up to rounding at a
// fraction of the cost (docs/results/speed.md).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>

namespace pdr::engine {

template <int N>
using VecN = Eigen::Matrix<double, N, 1>;
template <int N>
using MatN = Eigen::Matrix<double, N, N>;

/// F = I + sum of 3x3 blocks G at (row, col) (eqs. 11-12, 19 have this shape).
template <int N, int B>
struct BlockTransition {
  struct Block {
    int row = 0;  ///< first row of the block in F
    int col = 0;  ///< first column of the block in F
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
    bool scaled_identity = false;  ///< G = G(0,0) I: a scaled copy instead of a 3x3 product
  };
  std::array<Block, static_cast<std::size_t>(B)> blocks{};

  MatN<N> dense() const {
    MatN<N> F = MatN<N>::Identity();
    for (const auto& b : blocks) F.template block<3, 3>(b.row, b.col) += b.G;
    return F;
  }
};

/// z = H dx + noise with H = rows `index` of the identity: z_i measures dx[index[i]].
template <int N, int M>
struct SelectionMeasurement {
  static constexpr int kRows = M;
  std::array<int, static_cast<std::size_t>(M)> index{};
  VecN<M> r_diag = VecN<M>::Zero();  ///< measurement noise variances
  VecN<M> z = VecN<M>::Zero();       ///< residual

  Eigen::Matrix<double, M, N> H() const {
    Eigen::Matrix<double, M, N> h = Eigen::Matrix<double, M, N>::Zero();
    for (int i = 0; i < M; ++i) h(i, index[static_cast<std::size_t>(i)]) = 1.0;
    return h;
  }
};

/// What a selection update computes from P and z: S = H P H^T + R = L D L^T (L unit lower
/// triangular), W = L^-1 H P (kept transposed), V^T = W^T D^-1 and y = L^-1 z; the gain is
/// K = V^T L^-1, so dx = V^T y.
template <int N, int M>
struct SelectionFactors {
  Eigen::Matrix<double, N, M> Wt;
  Eigen::Matrix<double, N, M> Vt;
  MatN<M> L;
  VecN<M> D;
  VecN<M> y;
};

/// The factors of the update of a symmetric P by m into f (ErrorStateEkf::update's first half).
template <int N, int M>
void selection_factors(const MatN<N>& P, const SelectionMeasurement<N, M>& m, SelectionFactors<N, M>& f) {
  auto& Wt = f.Wt;  // (H P)^T, then W^T
  for (int j = 0; j < M; ++j) Wt.col(j) = P.col(m.index[static_cast<std::size_t>(j)]);
  MatN<M> S;
  for (int i = 0; i < M; ++i) S.row(i) = Wt.row(m.index[static_cast<std::size_t>(i)]);
  S.diagonal() += m.r_diag;
  auto& L = f.L;  // S = L D L^T
  auto& D = f.D;
  L = MatN<M>::Identity();  // not setIdentity(): its memset became a rep stos (docs/results/speed.md)
  for (int j = 0; j < M; ++j) {
    double d = S(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k) * D(k);
    D(j) = d;
    for (int i = j + 1; i < M; ++i) {
      double v = S(i, j);
      for (int k = 0; k < j; ++k) v -= L(i, k) * L(j, k) * D(k);
      L(i, j) = v / d;
    }
  }
  f.y = m.z;  // y = L^-1 z and W = L^-1 H P by forward substitution
  for (int i = 0; i < M; ++i)
    for (int k = 0; k < i; ++k) {
      Wt.col(i) -= L(i, k) * Wt.col(k);
      f.y(i) -= L(i, k) * f.y(k);
    }
  for (int i = 0; i < M; ++i) f.Vt.col(i) = Wt.col(i) * (1.0 / D(i));  // W^T D^-1
}

template <int N>
struct ErrorStateEkf {
  MatN<N> P = MatN<N>::Zero();  ///< error-state covariance

  /// P = F P F^T + Q, Q diagonal.
  void predict(const MatN<N>& F, const VecN<N>& q_diag) {
    P = (F * P * F.transpose()).eval();
    P.diagonal() += q_diag;
  }

  /// The same for F = I + G and a symmetric P: U = P F^T = P + P G^T, then F P F^T = U^T F^T,
  /// two passes over 3 columns per block (18 N multiply-adds) instead of two dense N^3 products;
  /// U^T = F P because P is symmetric. In place, block by block: a block must not read columns
  /// that an earlier block of the list wrote (true for transition_blocks; checked in debug).
  template <int B>
  void predict(const BlockTransition<N, B>& F, const VecN<N>& q_diag) {
#ifndef NDEBUG
    for (std::size_t i = 0; i < F.blocks.size(); ++i)
      for (std::size_t k = 0; k < i; ++k)
        eigen_assert(F.blocks[k].row + 3 <= F.blocks[i].col || F.blocks[i].col + 3 <= F.blocks[k].row);
#endif
    const auto times_Ft = [&] {  // P = P F^T, column blocks are contiguous in memory
      for (const auto& b : F.blocks) {
        if (b.scaled_identity)
          P.template middleCols<3>(b.row) += b.G(0, 0) * P.template middleCols<3>(b.col);
        else
          P.template middleCols<3>(b.row) += P.template middleCols<3>(b.col) * b.G.transpose();
      }
    };
    times_Ft();
    P.transposeInPlace();
    times_Ft();
    P.diagonal() += q_diag;
  }

  /// K = P H^T (H P H^T + R)^-1; dx = K z; P = (I - K H) P. Returns dx (the caller feeds it
  /// back into the nominal state, after which the error state is zero again).
  template <int M>
  VecN<N> update(const Eigen::Matrix<double, M, N>& H, const VecN<M>& r_diag, const VecN<M>& z) {
    MatN<M> S = H * P * H.transpose();
    S.diagonal() += r_diag;
    const Eigen::Matrix<double, N, M> K = P * H.transpose() * S.inverse();
    P = ((MatN<N>::Identity() - K * H) * P).eval();
    return K * z;
  }

  /// The same for a selection H and a symmetric P: H P H^T = P(sel, sel), (H P)^T = P(:, sel).
  /// With S = L D L^T (L unit lower triangular, no square roots) and W = L^-1 H P:
  /// K H P = W^T D^-1 W and dx = K z = W^T D^-1 L^-1 z: no K, no inverse; P stays symmetric
  /// by construction.
  template <int M>
  VecN<N> update(const SelectionMeasurement<N, M>& m) {
    SelectionFactors<N, M> f;
    return update(m, f);
  }

  /// The same, keeping the factorisation in `f` (the RTS smoother's record). Forced inline, so
  /// that the update above is one function with f its local (docs/results/speed.md, "Inlining in
  /// the IEZ step").
  template <int M>
  [[gnu::always_inline]] VecN<N> update(const SelectionMeasurement<N, M>& m, SelectionFactors<N, M>& f) {
    selection_factors(P, m, f);
    // P -= W^T D^-1 W on the lower triangle (from an even row, which vectorises), then mirrored.
    for (int col = 0; col < N; ++col)
      for (int row = col & ~1; row < N; ++row) P(row, col) -= f.Wt.row(row).dot(f.Vt.row(col));
    for (int col = 0; col < N; ++col)
      for (int row = col + 1; row < N; ++row) P(col, row) = P(row, col);
    return f.Vt.lazyProduct(f.y);
  }
};

}  // namespace pdr::engine
