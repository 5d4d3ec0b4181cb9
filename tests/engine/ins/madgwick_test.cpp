#include "engine/ins/madgwick.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "engine/ins/alignment.hpp"

using namespace pdr::engine;

TEST_CASE("quaternion and C_nb conversions are inverse and match eq. (25)", "[engine][madgwick]") {
  const Mat3 C = euler_to_C_nb(0.3, -1.1, 2.5);
  const Vec4 q = C_nb_to_quat(C);
  CHECK((quat_to_C_nb(q) - C).cwiseAbs().maxCoeff() < 1e-14);
  const Eigen::Quaterniond e(q[0], q[1], q[2], q[3]);  // Eigen: v' = q v q*
  CHECK((e.toRotationMatrix() - C).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("Madgwick at rest converges to the gravity-aligned attitude", "[engine][madgwick]") {
  const Mat3 C_true = euler_to_C_nb(0.4, -0.6, 0.0);
  const Vec3 b_f = C_true.transpose() * Vec3(0, 0, 9.81);
  Vec4 q(1, 0, 0, 0);  // start level: 0.7 rad off
  for (int k = 0; k < 3000; ++k) q = madgwick_update(q, Vec3::Zero(), b_f, 0.1, 0.01);
  const Vec3 up = quat_to_C_nb(q) * b_f.normalized();
  CHECK(std::acos(std::min(1.0, up.z())) < 1e-3);  // rad
}

TEST_CASE("with beta = 0 Madgwick is plain quaternion integration of the gyro", "[engine][madgwick]") {
  const Vec3 w(0.3, -0.5, 1.2);  // rad/s, constant
  Vec4 q(1, 0, 0, 0);
  for (int k = 0; k < 1000; ++k) q = madgwick_update(q, w, Vec3(0, 0, 9.81), 0.0, 0.001);
  // Exact rotation after 1 s: exp(w t / 2).
  const Eigen::Quaterniond exact(Eigen::AngleAxisd(w.norm() * 1.0, w.normalized()));
  const Eigen::Quaterniond got(q[0], q[1], q[2], q[3]);
  CHECK(got.angularDistance(exact) < 1e-5);  // rad: first-order step, 1 kHz
}

TEST_CASE("with beta = 0 Madgwick composes rotations about non-commuting axes in the body frame",
          "[engine][madgwick]") {
  // 1 s at 1 rad/s about body x, then 1 s at 1 rad/s about body y. A body-frame rate composes on
  // the right (q (x) dq, Madgwick 2010 eq. 11); on the left it would give Ry Rx, which differs
  // from Rx Ry by about 0.5 rad here.
  Vec4 q(1, 0, 0, 0);
  for (int k = 0; k < 1000; ++k) q = madgwick_update(q, Vec3(1, 0, 0), Vec3(0, 0, 9.81), 0.0, 0.001);
  for (int k = 0; k < 1000; ++k) q = madgwick_update(q, Vec3(0, 1, 0), Vec3(0, 0, 9.81), 0.0, 0.001);
  const Eigen::Quaterniond exact = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX())) *
                                   Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond swapped = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY())) *
                                     Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  REQUIRE(exact.angularDistance(swapped) > 0.4);  // rad: the case tells the two orders apart
  const Eigen::Quaterniond got(q[0], q[1], q[2], q[3]);
  CHECK(got.angularDistance(exact) < 1e-5);  // rad: first-order step at 1 kHz, as above
  // and C_nb maps body to navigation: the body y axis after the rotations is Rx Ry e_y = Rx e_y.
  const Vec3 n_y = quat_to_C_nb(q) * Vec3::UnitY();
  CHECK((n_y - Vec3(0, std::cos(1.0), std::sin(1.0))).norm() < 1e-5);
}

TEST_CASE("Madgwick skips the gradient step when the accelerometer reads zero", "[engine][madgwick]") {
  const Vec4 q = C_nb_to_quat(euler_to_C_nb(0.2, 0.1, 0.0));
  const Vec4 a = madgwick_update(q, Vec3(0.1, 0, 0), Vec3::Zero(), 0.5, 0.01);
  const Vec4 b = madgwick_update(q, Vec3(0.1, 0, 0), Vec3(0, 0, 9.81), 0.0, 0.01);
  CHECK((a - b).norm() < 1e-15);
}
