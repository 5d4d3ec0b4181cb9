#include "engine/ins/strapdown.hpp"

#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/ins/alignment.hpp"

using namespace pdr::engine;

TEST_CASE("rotation update keeps C orthonormal over many steps", "[engine][strapdown]") {
  Mat3 C = euler_to_C_nb(0.3, -0.5, 1.0);
  for (int k = 0; k < 10000; ++k) C = rotation_update(C, Vec3(3.0 * std::sin(0.01 * k), 5.0, -2.0), 0.01);
  CHECK((C * C.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(C.determinant() == Approx(1.0).margin(1e-12));
}

TEST_CASE("zero rate leaves C unchanged", "[engine][strapdown]") {
  const Mat3 C = euler_to_C_nb(0.1, 0.2, 0.3);
  CHECK((rotation_update(C, Vec3::Zero(), 0.01) - C).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("a constant rate about z turns C by w t (Pade approximation error below 1e-6)", "[engine][strapdown]") {
  Mat3 C = Mat3::Identity();
  for (int k = 0; k < 100; ++k) C = rotation_update(C, Vec3(0, 0, 1.0), 0.01);
  CHECK(std::atan2(C(1, 0), C(0, 0)) == Approx(1.0).margin(1e-5));
}

TEST_CASE("attitude correction removes a small attitude error", "[engine][strapdown]") {
  const Mat3 C_true = euler_to_C_nb(0.1, -0.2, 0.4);
  const Vec3 dphi(1e-3, -2e-3, 3e-3);  // estimate = (I + skew(dphi)) truth
  const Mat3 C_est = (Mat3::Identity() + skew(dphi)) * C_true;
  CHECK((attitude_correction(C_est, dphi) - C_true).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("a foot at rest stays put", "[engine][strapdown]") {
  NavState nav;
  nav.C_nb = euler_to_C_nb(0.2, -0.4, 0.0);
  const Vec3 b_f = nav.C_nb.transpose() * Vec3(0, 0, 9.81);
  nav.n_f = nav.C_nb * b_f;
  for (int k = 0; k < 1000; ++k) integrate_step(nav, rotation_update(nav.C_nb, Vec3::Zero(), 0.01), b_f, 0.01, 9.81);
  CHECK(nav.n_pos.norm() < 1e-12);
  CHECK(nav.n_vel.norm() < 1e-12);
}

TEST_CASE("trapezoidal integration of a constant acceleration is exact", "[engine][strapdown]") {
  NavState nav;
  const Vec3 b_f(1.0, 0, 9.81);  // 1 m/s^2 along x on top of gravity
  nav.n_f = b_f;
  for (int k = 0; k < 100; ++k) integrate_step(nav, Mat3::Identity(), b_f, 0.01, 9.81);
  CHECK(nav.n_vel.x() == Approx(1.0).epsilon(1e-12));
  CHECK(nav.n_pos.x() == Approx(0.5).epsilon(1e-12));
}
