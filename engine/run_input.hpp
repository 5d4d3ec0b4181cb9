#pragma once
// What an algorithm runs on: the IMU series plus what the recording stores beside it that a
// stance detector may use. Implicitly built from an ImuSeries, so `a.run(imu)` still works.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

/// Stored stance labels by variable name (1 = at rest), each one per IMU sample.
using StanceLabelSet = std::map<std::string, std::vector<std::uint8_t>>;

/// What a recording states about its own timing (its format's settings dt, time.use_timestamps
/// and alignment.seconds), handed by the harness to every algorithm beside the samples, so an
/// algorithm reads them whether or not it declares those parameters (docs/adding-an-algorithm.md
/// s3). Unset: the recording does not say.
struct RecordingFacts {
  std::optional<double> nominal_dt_s;       ///< the nominal (or fixed) step [s]
  std::optional<bool> use_timestamps;       ///< integrate over the recorded steps imu[k].t_s
  std::optional<double> alignment_seconds;  ///< the leading rest to level the attitude on [s]
  bool operator==(const RecordingFacts&) const = default;
};

struct RunInput {
  RunInput(const ImuSeries& series) : imu(series) {}  // NOLINT: implicit on purpose
  const ImuSeries& imu;
  const StanceLabelSet* labels = nullptr;        ///< for stance.detector=labels
  const std::vector<Vec3>* truth_pos = nullptr;  ///< truth position per IMU sample (VICON detector) [m]
  RecordingFacts facts;                          ///< the recording's step, timestamps, alignment window
};

}  // namespace pdr::engine
