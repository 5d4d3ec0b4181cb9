#pragma once
// A truth file per recording, as a user's dataset description declares it (docs/usage/datasets.md
// s"Truth files"): a trajectory (time and x, y, z) or footsteps (stride number and x, y[, z]) in a
// CSV beside each recording. The description's reader (experiments/dataset_catalog) converts its
// units to the factors here; this reads the numbers.
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include "datasets/formats/csv_format.hpp"
#include "datasets/ground_truth.hpp"

namespace pdr::datasets {

enum class TruthFileKind { kTrajectory, kFootsteps };

struct TruthFileSpec {
  TruthFileKind kind = TruthFileKind::kTrajectory;
  /// The file's name beside the recording: "{name}" is the recording file's name without its
  /// extension, "{imu}" the IMU number (e.g. "{name}_gt.csv").
  std::string pattern;
  char delimiter = ',';
  std::size_t skip_lines = 0;      ///< non-blank lines before the header or the data
  bool header = true;              ///< the first line after those names the columns
  std::optional<Column> time;      ///< trajectory: none = one row per IMU sample
  double time_scale_s = 1.0;       ///< s per unit of the time column
  double time_offset_s = 0.0;      ///< added to the truth's times to put them on the IMU's clock
  Column stride;                   ///< footsteps: the stride number
  std::array<Column, 3> position;  ///< x, y, z; footsteps' z may be left out (number 0): 0 m
  double position_scale_m = 1.0;   ///< m per unit of the position columns
  std::string frame;               ///< in words, e.g. "motion-capture room, z up"
  bool z_up = true;
  bool left_handed = false;  ///< a mirrored frame (compared after negating y)
};

/// The truth file's path for the recording read from `recording_path` (IMU `imu`).
std::string truth_file_path(const TruthFileSpec& spec, const std::string& recording_path, int imu);

/// Reads the truth file at `path` for a recording of `imu_samples` samples. A trajectory without
/// a time column must have one row per IMU sample. Throws InputError naming file:line (missing
/// column, a field that is not a number, NaN, too few rows, strides not consecutive, time not
/// increasing).
GroundTruth read_truth_file(const std::string& path, const TruthFileSpec& spec, std::size_t imu_samples);

}  // namespace pdr::datasets
