#include "datasets/recording.hpp"

#include <catch2/catch.hpp>

#include "datasets/formats/loader.hpp"

using namespace pdr::datasets;

TEST_CASE("recording_id: the file's name, then the sensor where the file holds several", "[datasets][recording]") {
  CHECK(recording_id("/data/walk.csv", 1, SensorNaming::kSingle) == "walk.csv");
  CHECK(recording_id("/data/conf-3333-x.csv", 2, SensorNaming::kImuNumber) == "conf-3333-x.csv#imu2");
  CHECK(recording_id("imu_sample.csv", 1, SensorNaming::kFoot) == "imu_sample.csv#left");
  CHECK(recording_id("imu_sample.csv", 2, SensorNaming::kFoot) == "imu_sample.csv#right");
  CHECK(sensor_naming("iez", 1) == SensorNaming::kImuNumber);  // two IMUs in every prototype file
  CHECK(sensor_naming("gaitmap", 2) == SensorNaming::kFoot);
  CHECK(sensor_naming("si", 1) == SensorNaming::kSingle);
  CHECK(sensor_naming("/my/format.yaml", 2) == SensorNaming::kImuNumber);
}
