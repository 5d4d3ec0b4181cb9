#include "engine/ins/mpu6050.hpp"

#include <catch2/catch.hpp>

using namespace pdr::engine;

TEST_CASE("one g of counts is 9.81 m/s^2 in every accelerometer range", "[engine][mpu6050]") {
  CHECK(accel_counts_to_mps2(16384, 0) == 9.81);
  CHECK(accel_counts_to_mps2(8192, 1) == 9.81);
  CHECK(accel_counts_to_mps2(4096, 2) == 9.81);
  CHECK(accel_counts_to_mps2(2048, 3) == 9.81);
  CHECK(accel_counts_to_mps2(-32768, 0) == Approx(-2.0 * 9.81));
}

TEST_CASE("gyro counts convert through deg/s to rad/s", "[engine][mpu6050]") {
  CHECK(gyro_counts_to_radps(131, 0) == Approx(kPi / 180.0).epsilon(1e-15));
  CHECK(gyro_counts_to_radps(164, 3) == Approx(10.0 * kPi / 180.0).epsilon(1e-15));
  CHECK(gyro_counts_to_radps(32767, 0) == Approx(32767.0 / 131.0 * kPi / 180.0).epsilon(1e-15));
}

TEST_CASE("only the int16 limits count as saturated", "[engine][mpu6050]") {
  CHECK(is_saturated(-32768));
  CHECK(is_saturated(32767));
  CHECK_FALSE(is_saturated(32766));
  CHECK_FALSE(is_saturated(0));
}

TEST_CASE("configuration codes round-trip and reject bad codes", "[engine][mpu6050]") {
  REQUIRE(parse_config_code("C03"));
  CHECK(*parse_config_code("C03") == RangeConfig{0, 3});
  CHECK(config_code(RangeConfig{3, 0}) == "C30");
  CHECK_FALSE(parse_config_code("C4"));
  CHECK_FALSE(parse_config_code("C40"));
  CHECK_FALSE(parse_config_code("X33"));
}
