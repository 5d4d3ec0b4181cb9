#pragma once
// One IMU's recording of one walk, as every loader and dataset source delivers it.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "datasets/ground_truth.hpp"
#include "engine/ins/mpu6050.hpp"
#include "engine/run_input.hpp"
#include "engine/types.hpp"

namespace pdr::datasets {

/// Saturated readings: per axis, and samples with any axis saturated.
struct ClipCounts {
  std::array<std::size_t, 3> accel_axis{};
  std::array<std::size_t, 3> gyro_axis{};
  std::size_t accel_samples = 0;
  std::size_t gyro_samples = 0;
};

struct Recording {
  std::string id;      ///< e.g. "conf-3333-coleta04-02-06-21-5ds_03.csv#imu2"
  std::string source;  ///< file path or generator description
  int imu = 1;
  std::optional<engine::RangeConfig> config;  ///< known for the prototype's files
  engine::ImuSeries samples;                  ///< SI, timestamps kept [s]
  ClipCounts clipped;
  std::optional<double> true_length_m;  ///< D_T of eq. (30)-(31), when the truth gives one
  GroundTruth truth;                    ///< what the dataset knows of the true motion (monostate: nothing)
  /// Per-sample stance labels stored with the recording, by variable name (e.g. PyShoe's
  /// `zv_shoe_opt`, a CSV column), 1 = at rest; each as long as `samples`.
  std::map<std::string, std::vector<std::uint8_t>> labels;
  /// Named numbers stored with the recording (e.g. PyShoe's per-trial thresholds `G_shoe_opt`).
  std::map<std::string, double> scalars;
  /// The step, timestamps and alignment window its format states (recording_facts in
  /// csv_format.hpp); every algorithm receives them in RunInput::facts.
  engine::RecordingFacts facts;
};

/// How a file holding several sensors names the one a recording was read from.
enum class SensorNaming { kSingle, kImuNumber, kFoot };

/// A recording's id: the file's name, then "#imuN" (kImuNumber) or "#left" / "#right" (kFoot:
/// IMU 1 / 2 of a format that knows its feet). The one rule of every loader, and of the sweep's
/// list of walks before any file is read.
std::string recording_id(const std::string& path, int imu, SensorNaming naming);

/// What an algorithm runs on for this recording: the samples, the stored stance labels, and the
/// truth positions when the truth is a trajectory sampled with the IMU (VICON detector).
inline engine::RunInput run_input(const Recording& r) {
  engine::RunInput in(r.samples);
  in.labels = &r.labels;
  in.facts = r.facts;
  if (const auto* t = std::get_if<TrajectoryTruth>(&r.truth);
      t && t->per_imu_sample && t->pos_m.size() == r.samples.size())
    in.truth_pos = &t->pos_m;
  return in;
}

}  // namespace pdr::datasets
