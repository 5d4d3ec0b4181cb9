#include "datasets/recording.hpp"

#include <filesystem>

namespace pdr::datasets {

std::string recording_id(const std::string& path, int imu, SensorNaming naming) {
  std::string id = std::filesystem::path(path).filename().string();
  if (naming == SensorNaming::kImuNumber) id += "#imu" + std::to_string(imu);
  if (naming == SensorNaming::kFoot) id += imu == 2 ? "#right" : "#left";
  return id;
}

}  // namespace pdr::datasets
