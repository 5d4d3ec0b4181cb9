// The RTS smoother (engine/filters/rts_smoother.hpp) on a linear-Gaussian model, where the smoothed
// states must equal the batch least-squares solution (the maximum a posteriori trajectory of
// all measurements, Rauch, Tung and Striebel 1965), whatever the checkpoint segment.
#include "engine/filters/rts_smoother.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include "support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {
constexpr int kToyN = 2;  // position, velocity of a random-acceleration particle
using ToyMat = MatN<kToyN>;
using ToyVec = VecN<kToyN>;

struct Toy {
  double dt = 0.1, r = 0.04;
  ToyMat A = (ToyMat() << 1.0, 0.1, 0.0, 1.0).finished();
  ToyVec q = ToyVec(1e-4, 4e-3);  // process noise variances
  Eigen::Matrix<double, 1, kToyN> H = (Eigen::Matrix<double, 1, kToyN>() << 1.0, 0.0).finished();
  ToyVec m0 = ToyVec(0.3, -0.2);
  ToyMat P0 = (ToyMat() << 0.5, 0.1, 0.1, 0.3).finished();
  std::size_t n = 60;
  bool measured(std::size_t k) const { return k % 3 == 1 || (k > 30 && k < 40); }
  /// A second, two-row update (position and velocity, after the first): S is a full 2x2, so
  /// the smoother's triangular factor is exercised.
  bool both(std::size_t k) const { return k % 7 == 3 || k == 34; }
};

/// Filter and smoother; returns the smoothed states. y2[k]: the two-row measurement.
std::vector<ToyVec> smooth_toy(const Toy& m, const std::vector<double>& y, const std::vector<ToyVec>& y2,
                               std::size_t segment, std::vector<ToyVec>* filtered = nullptr) {
  std::vector<ToyVec> x(m.n);
  RtsSmoother<kToyN> rts(m.n, segment);
  // One closed-loop step: nominal x- = A x, error covariance predicted, then z = H x- - y
  // (estimate minus measurement, as a ZUPT's) gives dx and x = x- - dx; then z2 = x - y2.
  std::vector<Eigen::Matrix<double, 1, 1>> z(m.n);  // residuals, logged for the replay
  std::vector<ToyVec> z2(m.n);
  const Eigen::Matrix<double, 1, 1> r(m.r);
  // x_k: the forward pass corrects it (and computes the residuals); the replay passes nullptr.
  const auto step = [&](std::size_t k, const ToyMat& P_prev, RtsStep<kToyN>& st, ToyVec* x_k) {
    st.F = m.A;
    ErrorStateEkf<kToyN> ekf;
    ekf.P = P_prev;
    ekf.predict(m.A, m.q);
    if (m.measured(k)) {  // H = [1 0] selects the position
      if (x_k) z[k](0) = (m.H * *x_k)(0) - y[k];
      SelectionMeasurement<kToyN, 1> sel;
      sel.index = {0};
      sel.r_diag = r;
      sel.z = z[k];
      SelectionFactors<kToyN, 1> f;
      const ToyVec dx = ekf.update(sel, f);
      st.add(sel, f);
      if (x_k) *x_k -= dx;
    }
    if (m.both(k)) {
      if (x_k) z2[k] = *x_k - y2[k];
      SelectionMeasurement<kToyN, 2> sel;
      sel.index = {0, 1};
      sel.r_diag.setConstant(m.r);
      sel.z = z2[k];
      SelectionFactors<kToyN, 2> f;
      const ToyVec dx = ekf.update(sel, f);
      st.add(sel, f);
      if (x_k) *x_k -= dx;
    }
    st.P_post = ekf.P;
  };
  ToyMat P = m.P0;
  x[0] = m.m0;
  rts.store(0, P);
  for (std::size_t k = 1; k < m.n; ++k) {
    x[k] = m.A * x[k - 1];
    RtsStep<kToyN> st;
    step(k, P, st, &x[k]);
    P = st.P_post;
    rts.store(k, P);
  }
  if (filtered) *filtered = x;
  rts.smooth([&](std::size_t k, const ToyMat& P_prev, RtsStep<kToyN>& st) { step(k, P_prev, st, nullptr); },
             [&](std::size_t k, const ToyVec& s) { x[k] -= s; });
  return x;
}

/// argmin |x0 - m0|^2_P0 + sum |x_k - A x_{k-1}|^2_Q + sum (y_k - H x_k)^2 / r.
std::vector<ToyVec> batch_least_squares(const Toy& m, const std::vector<double>& y, const std::vector<ToyVec>& y2) {
  const auto n = static_cast<Eigen::Index>(m.n);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(kToyN * n, kToyN * n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(kToyN * n);
  const ToyMat P0i = m.P0.inverse();
  J.topLeftCorner<kToyN, kToyN>() += P0i;
  b.head<kToyN>() += P0i * m.m0;
  const ToyMat Qi = m.q.cwiseInverse().asDiagonal();
  for (Eigen::Index k = 1; k < n; ++k) {  // residual x_k - A x_{k-1}: rows [-A  I]
    Eigen::Matrix<double, kToyN, 2 * kToyN> D;
    D << -m.A, ToyMat::Identity();
    J.block<2 * kToyN, 2 * kToyN>(kToyN * (k - 1), kToyN * (k - 1)) += D.transpose() * Qi * D;
  }
  for (std::size_t k = 0; k < m.n; ++k)
    if (k > 0 && m.measured(k)) {
      const auto kk = static_cast<Eigen::Index>(k);
      J.block<kToyN, kToyN>(kToyN * kk, kToyN * kk) += m.H.transpose() * m.H / m.r;
      b.segment<kToyN>(kToyN * kk) += m.H.transpose() * y[k] / m.r;
    }
  for (std::size_t k = 1; k < m.n; ++k)
    if (m.both(k)) {  // + |y2_k - x_k|^2 / r
      const auto kk = static_cast<Eigen::Index>(k);
      J.block<kToyN, kToyN>(kToyN * kk, kToyN * kk) += ToyMat::Identity() / m.r;
      b.segment<kToyN>(kToyN * kk) += y2[k] / m.r;
    }
  const Eigen::VectorXd X = J.ldlt().solve(b);
  std::vector<ToyVec> out(m.n);
  for (Eigen::Index k = 0; k < n; ++k) out[static_cast<std::size_t>(k)] = X.segment<kToyN>(kToyN * k);
  return out;
}
}  // namespace

TEST_CASE("RTS on a linear-Gaussian model equals batch least squares, for any checkpoint segment",
          "[engine][rts_smoother]") {
  const Toy m;
  pdr::test::TestNoise noise(3);
  std::vector<double> y(m.n);
  std::vector<ToyVec> y2(m.n);
  double pos = 0.0, vel = 1.0;
  for (std::size_t k = 0; k < m.n; ++k) {
    vel += 0.06 * noise.normal();
    pos += vel * m.dt;
    y[k] = pos + 0.2 * noise.normal();
    y2[k] = ToyVec(pos + 0.2 * noise.normal(), vel + 0.2 * noise.normal());
  }
  const auto ls = batch_least_squares(m, y, y2);
  std::vector<ToyVec> filtered;
  for (std::size_t segment : {std::size_t{0}, std::size_t{1}, std::size_t{4}, std::size_t{7}, m.n}) {
    INFO("segment " << segment);
    const auto sm = smooth_toy(m, y, y2, segment, &filtered);
    double worst = 0.0, moved = 0.0;
    for (std::size_t k = 0; k < m.n; ++k) {
      worst = std::max(worst, (sm[k] - ls[k]).cwiseAbs().maxCoeff());
      moved = std::max(moved, (sm[k] - filtered[k]).cwiseAbs().maxCoeff());
    }
    CHECK(worst < 1e-9);                  // m; rounding of the filter and of the normal equations
    CHECK(moved > 1e-2);                  // the smoother did change the filtered states
    CHECK(sm.back() == filtered.back());  // the last smoothed state is the filtered one
  }
}
