#include "engine/ins/alignment.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

using namespace pdr::engine;

TEST_CASE("alignment recovers a known tilt and the mean gyro bias", "[engine][alignment]") {
  const Mat3 C_true = euler_to_C_nb(0.2, -0.3, 0.0);
  ImuSeries imu(200);
  for (auto& m : imu) {
    m.b_f = C_true.transpose() * Vec3(0, 0, 9.81);
    m.b_omega = Vec3(0.01, -0.02, 0.03);
  }
  const Alignment a = align_static(imu, kDefaultAlignment);
  CHECK(a.roll == Approx(0.2).margin(1e-12));
  CHECK(a.pitch == Approx(-0.3).margin(1e-12));
  CHECK(a.yaw == 0.0);
  CHECK((a.C_nb - C_true).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((a.b_gyro - Vec3(0.01, -0.02, 0.03)).norm() < 1e-15);
  CHECK(a.b_accel.norm() == 0.0);
}

TEST_CASE("C_nb from Euler angles is the Z-Y-X product", "[engine][alignment]") {
  const Mat3 C = euler_to_C_nb(0.1, 0.2, 0.3);
  const Mat3 Rz = Eigen::AngleAxisd(0.3, Vec3::UnitZ()).toRotationMatrix();
  const Mat3 Ry = Eigen::AngleAxisd(0.2, Vec3::UnitY()).toRotationMatrix();
  const Mat3 Rx = Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix();
  CHECK((C - Rz * Ry * Rx).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("alignment of a sensor mounted z down finds the roll near 180 degrees", "[engine][alignment]") {
  // PyShoe's VICON trials read about -9.8 m/s^2 on z at rest (pyshoe-vicon README).
  const Mat3 C_true = euler_to_C_nb(2.9, 0.25, 0.0);
  ImuSeries imu(200);
  for (auto& m : imu) m.b_f = C_true.transpose() * Vec3(0, 0, 9.81);
  const Alignment a = align_static(imu, kDefaultAlignment);
  CHECK(a.roll == Approx(2.9).margin(1e-12));
  CHECK((a.C_nb * imu[0].b_f - Vec3(0, 0, 9.81)).norm() < 1e-12);  // gravity up in n
}
