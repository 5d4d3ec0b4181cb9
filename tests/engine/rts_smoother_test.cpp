// The RTS smoother (engine/rts_smoother.hpp) on a linear-Gaussian model, where the smoothed
// states must equal the batch least-squares solution (the maximum a posteriori trajectory of
// all measurements, Rauch, Tung and Striebel 1965), whatever the checkpoint segment.
#include "engine/rts_smoother.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {
constexpr int N = 2;  // position, velocity of a random-acceleration particle
using Mat = MatN<N>;
using Vec = VecN<N>;

struct Toy {
  double dt = 0.1, r = 0.04;
  Mat A = (Mat() << 1.0, 0.1, 0.0, 1.0).finished();
  Vec q = Vec(1e-4, 4e-3);                // process noise variances
  Eigen::Matrix<double, 1, N> H = (Eigen::Matrix<double, 1, N>() << 1.0, 0.0).finished();
  Vec m0 = Vec(0.3, -0.2);
  Mat P0 = (Mat() << 0.5, 0.1, 0.1, 0.3).finished();
  std::size_t n = 60;
  bool measured(std::size_t k) const { return k % 3 == 1 || (k > 30 && k < 40); }
};

/// Filter and smoother; returns the smoothed states.
std::vector<Vec> smooth_toy(const Toy& m, const std::vector<double>& y, std::size_t segment,
                            std::vector<Vec>* filtered = nullptr) {
  std::vector<Vec> x(m.n);
  RtsSmoother<N> rts(m.n, segment);
  // One closed-loop step: nominal x- = A x, error covariance predicted, then z = H x- - y
  // (estimate minus measurement, as a ZUPT's) gives dx and x = x- - dx.
  std::vector<Eigen::Matrix<double, 1, 1>> z(m.n);  // residuals, logged for the replay
  const Eigen::Matrix<double, 1, 1> r(m.r);
  const auto step = [&](std::size_t k, const Mat& P_prev, RtsStep<N>& st) {
    st.F = m.A;
    ErrorStateEkf<N> ekf;
    ekf.P = P_prev;
    ekf.predict(m.A, m.q);
    Vec dx = Vec::Zero();
    if (m.measured(k)) {
      st.add(rts_update<N, 1>(ekf.P, m.H, r, z[k]));
      dx = ekf.update<1>(m.H, r, z[k]);
    }
    st.P_post = ekf.P;
    return dx;
  };
  Mat P = m.P0;
  x[0] = m.m0;
  rts.store(0, P);
  for (std::size_t k = 1; k < m.n; ++k) {
    x[k] = m.A * x[k - 1];
    z[k](0) = (m.H * x[k])(0) - y[k];
    RtsStep<N> st;
    x[k] -= step(k, P, st);
    P = st.P_post;
    rts.store(k, P);
  }
  if (filtered) *filtered = x;
  rts.smooth([&](std::size_t k, const Mat& P_prev, RtsStep<N>& st) { step(k, P_prev, st); },
             [&](std::size_t k, const Vec& s) { x[k] -= s; });
  return x;
}

/// argmin |x0 - m0|^2_P0 + sum |x_k - A x_{k-1}|^2_Q + sum (y_k - H x_k)^2 / r.
std::vector<Vec> batch_least_squares(const Toy& m, const std::vector<double>& y) {
  const auto n = static_cast<Eigen::Index>(m.n);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N * n, N * n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(N * n);
  const Mat P0i = m.P0.inverse();
  J.topLeftCorner<N, N>() += P0i;
  b.head<N>() += P0i * m.m0;
  const Mat Qi = m.q.cwiseInverse().asDiagonal();
  for (Eigen::Index k = 1; k < n; ++k) {  // residual x_k - A x_{k-1}: rows [-A  I]
    Eigen::Matrix<double, N, 2 * N> D;
    D << -m.A, Mat::Identity();
    J.block<2 * N, 2 * N>(N * (k - 1), N * (k - 1)) += D.transpose() * Qi * D;
  }
  for (std::size_t k = 0; k < m.n; ++k)
    if (k > 0 && m.measured(k)) {
      const auto kk = static_cast<Eigen::Index>(k);
      J.block<N, N>(N * kk, N * kk) += m.H.transpose() * m.H / m.r;
      b.segment<N>(N * kk) += m.H.transpose() * y[k] / m.r;
    }
  const Eigen::VectorXd X = J.ldlt().solve(b);
  std::vector<Vec> out(m.n);
  for (Eigen::Index k = 0; k < n; ++k) out[static_cast<std::size_t>(k)] = X.segment<N>(N * k);
  return out;
}
}  // namespace

TEST_CASE("RTS on a linear-Gaussian model equals batch least squares, for any checkpoint segment",
          "[engine][rts_smoother]") {
  const Toy m;
  pdr::test::TestNoise noise(3);
  std::vector<double> y(m.n);
  double pos = 0.0, vel = 1.0;
  for (std::size_t k = 0; k < m.n; ++k) {
    vel += 0.06 * noise.normal();
    pos += vel * m.dt;
    y[k] = pos + 0.2 * noise.normal();
  }
  const auto ls = batch_least_squares(m, y);
  std::vector<Vec> filtered;
  for (std::size_t segment : {std::size_t{0}, std::size_t{1}, std::size_t{4}, std::size_t{7}, m.n}) {
    INFO("segment " << segment);
    const auto sm = smooth_toy(m, y, segment, &filtered);
    double worst = 0.0, moved = 0.0;
    for (std::size_t k = 0; k < m.n; ++k) {
      worst = std::max(worst, (sm[k] - ls[k]).cwiseAbs().maxCoeff());
      moved = std::max(moved, (sm[k] - filtered[k]).cwiseAbs().maxCoeff());
    }
    CHECK(worst < 1e-9);   // m; rounding of the filter and of the normal equations
    CHECK(moved > 1e-2);   // the smoother did change the filtered states
    CHECK(sm.back() == filtered.back());  // the last smoothed state is the filtered one
  }
}
