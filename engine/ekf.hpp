#pragma once
// One error-state EKF step (predict, update), independent of what the states mean.
// Models supply F, Q and the measurements; the filter only does the algebra of
// paper eqs. (13)-(16) (with the "+Q"/"+R" of the reference; the paper prints "-").
// Two forms of each step: dense matrices, and the structure the IEZ models have (F = I plus a
// few 3x3 blocks, H = rows of the identity), which gives the same P up to rounding at a
// fraction of the cost (issue 7).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>

namespace pdr::engine {

template <int N> using VecN = Eigen::Matrix<double, N, 1>;
template <int N> using MatN = Eigen::Matrix<double, N, N>;

/// F = I + sum of 3x3 blocks G at (row, col) (eqs. 11-12, 19 have this shape).
template <int N, int B>
struct BlockTransition {
  struct Block {
    int row = 0;  ///< first row of the block in F
    int col = 0;  ///< first column of the block in F
    Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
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
  std::array<int, static_cast<std::size_t>(M)> index{};
  VecN<M> r_diag = VecN<M>::Zero();  ///< measurement noise variances
  VecN<M> z = VecN<M>::Zero();       ///< residual

  Eigen::Matrix<double, M, N> H() const {
    Eigen::Matrix<double, M, N> h = Eigen::Matrix<double, M, N>::Zero();
    for (int i = 0; i < M; ++i) h(i, index[static_cast<std::size_t>(i)]) = 1.0;
    return h;
  }
};

template <int N>
struct ErrorStateEkf {
  MatN<N> P = MatN<N>::Zero();  ///< error-state covariance

  /// P = F P F^T + Q, Q diagonal.
  void predict(const MatN<N>& F, const VecN<N>& q_diag) {
    P = (F * P * F.transpose()).eval();
    P.diagonal() += q_diag;
  }

  /// The same for F = I + G: F P F^T = T + T G^T with T = P + G P, one 3-row and one
  /// 3-column product per block (18 N multiply-adds) instead of two dense N^3 products.
  template <int B>
  void predict(const BlockTransition<N, B>& F, const VecN<N>& q_diag) {
    MatN<N> T = P;
    for (const auto& b : F.blocks) T.template middleRows<3>(b.row).noalias() += b.G * P.template middleRows<3>(b.col);
    P = T;
    for (const auto& b : F.blocks)
      P.template middleCols<3>(b.row).noalias() += T.template middleCols<3>(b.col) * b.G.transpose();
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

  /// The same for a selection H: H P H^T = P(sel, sel), P H^T = P(:, sel), H P = P(sel, :),
  /// so K = P(:, sel) S^-1 and (I - K H) P = P - K P(sel, :).
  template <int M>
  VecN<N> update(const SelectionMeasurement<N, M>& m) {
    Eigen::Matrix<double, N, M> PHt;
    Eigen::Matrix<double, M, N> HP;
    for (int j = 0; j < M; ++j) {
      const int i = m.index[static_cast<std::size_t>(j)];
      PHt.col(j) = P.col(i);
      HP.row(j) = P.row(i);
    }
    MatN<M> S;
    for (int j = 0; j < M; ++j) S.col(j) = HP.col(m.index[static_cast<std::size_t>(j)]);
    S.diagonal() += m.r_diag;
    Eigen::Matrix<double, N, M> K;
    if constexpr (M <= 4) {
      K.noalias() = PHt * S.inverse();  // closed-form inverse for small S
    } else {
      K.noalias() = S.llt().solve(PHt.transpose()).transpose();  // S symmetric positive definite
    }
    P -= K.lazyProduct(HP);  // coefficient-wise: depth M is too small for a blocked GEMM
    return K * m.z;
  }
};

}  // namespace pdr::engine
