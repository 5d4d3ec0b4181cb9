// The structured EKF steps (F = I + blocks, H = selection) against the dense algebra of
// eqs. (13)-(16) on random symmetric covariances, for both layouts.
#include "engine/filters/ekf.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cstdlib>

#include "engine/filters/measurements.hpp"

using namespace pdr::engine;

namespace {
template <int N>
MatN<N> random_covariance(unsigned seed) {
  std::srand(seed);
  const MatN<N> A = MatN<N>::Random();
  return A * A.transpose() + MatN<N>::Identity();
}
}  // namespace

TEST_CASE("blockwise predict equals F P F^T + Q", "[engine][ekf]") {
  const Vec3 n_f(0.3, -0.2, 9.9);
  const Mat3 C = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  ErrorStateEkf<15> a, b;
  a.P = b.P = random_covariance<15>(1);
  const auto F = transition_blocks<ErrorState15>(n_f, C, 0.01);
  const VecN<15> q = VecN<15>::LinSpaced(1e-6, 1e-4);
  a.predict(F, q);
  b.predict(transition_matrix<ErrorState15>(n_f, C, 0.01), q);
  CHECK((a.P - b.P).cwiseAbs().maxCoeff() < 1e-12 * b.P.cwiseAbs().maxCoeff());
  CHECK(F.dense() == transition_matrix<ErrorState15>(n_f, C, 0.01));
  ErrorStateEkf<9> c, d;
  c.P = d.P = random_covariance<9>(2);
  c.predict(transition_blocks<ErrorState9>(n_f, C, 0.01), VecN<9>::Constant(1e-5));
  d.predict(transition_matrix<ErrorState9>(n_f, C, 0.01), VecN<9>::Constant(1e-5));
  CHECK((c.P - d.P).cwiseAbs().maxCoeff() < 1e-12 * d.P.cwiseAbs().maxCoeff());
}

TEST_CASE("selection update equals the dense Kalman update and keeps P symmetric", "[engine][ekf]") {
  ErrorStateEkf<15> a, b;
  a.P = b.P = random_covariance<15>(3);
  const auto m = zupt_zaru_selection<ErrorState15>(Vec3(0.1, -0.2, 0.05), Vec3(0.01, 0.0, -0.02), 0.01, 0.1);
  const auto md = zupt_zaru<ErrorState15>(Vec3(0.1, -0.2, 0.05), Vec3(0.01, 0.0, -0.02), 0.01, 0.1);
  CHECK(m.H() == md.H);
  const VecN<15> dx_a = a.update(m);
  const VecN<15> dx_b = b.update(md.H, md.r_diag, md.z);
  CHECK((dx_a - dx_b).cwiseAbs().maxCoeff() < 1e-12 * dx_b.cwiseAbs().maxCoeff());
  CHECK((a.P - b.P).cwiseAbs().maxCoeff() < 1e-12 * b.P.cwiseAbs().maxCoeff());
  CHECK(a.P == a.P.transpose());
  ErrorStateEkf<9> c, d;
  c.P = d.P = random_covariance<9>(4);
  const auto m9 = zupt_selection<ErrorState9>(Vec3(0.3, 0.1, -0.1), 0.01);
  const auto m9d = zupt<ErrorState9>(Vec3(0.3, 0.1, -0.1), 0.01);
  const VecN<9> dx_c = c.update(m9);
  const VecN<9> dx_d = d.update(m9d.H, m9d.r_diag, m9d.z);
  CHECK((dx_c - dx_d).cwiseAbs().maxCoeff() < 1e-12 * dx_d.cwiseAbs().maxCoeff());
  CHECK((c.P - d.P).cwiseAbs().maxCoeff() < 1e-12 * d.P.cwiseAbs().maxCoeff());
}
