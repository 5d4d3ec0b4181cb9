#pragma once
// One error-state EKF step (predict, update), independent of what the states mean.
// Models supply F, Q and the measurements; the filter only does the algebra of
// paper eqs. (13)-(16) (with the "+Q"/"+R" of the reference; the paper prints "-").
#include <Eigen/Core>
#include <Eigen/LU>

namespace pdr::engine {

template <int N> using VecN = Eigen::Matrix<double, N, 1>;
template <int N> using MatN = Eigen::Matrix<double, N, N>;

template <int N>
struct ErrorStateEkf {
  MatN<N> P = MatN<N>::Zero();  ///< error-state covariance

  /// P = F P F^T + Q, Q diagonal.
  void predict(const MatN<N>& F, const VecN<N>& q_diag) {
    P = (F * P * F.transpose()).eval();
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
};

}  // namespace pdr::engine
