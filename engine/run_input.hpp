#pragma once
// What an algorithm runs on: the IMU series plus what the recording stores beside it that a
// stance detector may use. Implicitly built from an ImuSeries, so `a.run(imu)` still works.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

/// Stored stance labels by variable name (1 = at rest), each one per IMU sample.
using StanceLabelSet = std::map<std::string, std::vector<std::uint8_t>>;

struct RunInput {
  RunInput(const ImuSeries& series) : imu(series) {}  // NOLINT: implicit on purpose
  const ImuSeries& imu;
  const StanceLabelSet* labels = nullptr;        ///< for stance.detector=labels
  const std::vector<Vec3>* truth_pos = nullptr;  ///< truth position per IMU sample (VICON detector) [m]
};

}  // namespace pdr::engine
