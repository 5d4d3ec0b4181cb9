#pragma once
// A CSV layout described as data: which column holds the time and each sensor axis, in which
// unit and with which sign. The prototype's, x-io's and the SI formats are instances; users
// describe their own in a few lines of YAML (datasets/catalog/format_file.hpp).
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "datasets/recording.hpp"
#include "engine/run_input.hpp"

namespace pdr::datasets {

/// kSamples: the column is a sample number; time = number / nominal_rate_hz.
enum class TimeUnit { kSeconds, kMilliseconds, kMicroseconds, kSamples };
/// kCounts: raw MPU-6050 int16 counts converted with a range index 0..3 (docs/methods/mpu6050.md s2);
/// saturated counts are counted as clipping.
enum class SensorUnit { kMps2, kG, kRadps, kDegps, kCounts };

/// A column by its header name, or by its 1-based number when `name` is empty.
struct Column {
  std::string name;
  std::size_t number = 0;
  double sign = 1.0;  ///< +1 or -1: multiplies the converted value (axis flips)
};

/// The column with this header name (a built-in or dataset format's description).
inline Column column_named(std::string name, double sign = 1.0) { return Column{std::move(name), 0, sign}; }

/// An integer column of 0/1 stance flags (1 = at rest), loaded as Recording::labels[name]
/// for stance.detector=labels (engine/stance/stance.hpp).
struct LabelColumn {
  std::string name;  ///< the label variable, e.g. "zv_foot"
  Column column;
};

/// Three columns giving the body x, y, z axes (so the axis order is the order listed here).
struct AxisColumns {
  std::array<Column, 3> axes;
  SensorUnit unit = SensorUnit::kMps2;
  std::optional<int> range;  ///< counts only: range index; nullopt = the recording's configuration
};

struct CsvFormat {
  std::string name;  ///< "iez", "xio", "si" or the description file
  char delimiter = ',';
  std::size_t skip_lines = 0;  ///< non-blank lines skipped before the header or the data
  bool header = false;         ///< the first line after those names the columns
  /// Header lines (with `header`): a column's name is its cells on these lines joined by "/",
  /// e.g. gaitmap's "left_sensor/acc_x" (shared/datasets/gaitmap/README.md).
  std::size_t header_rows = 1;
  std::size_t columns = 0;  ///< fields every row must have; 0 = as many as the header
  Column time;
  TimeUnit time_unit = TimeUnit::kSeconds;
  AxisColumns accel{{}, SensorUnit::kMps2, std::nullopt};
  AxisColumns gyro{{}, SensorUnit::kRadps, std::nullopt};
  double g_mps2 = engine::kReferenceGravity;  ///< value of 1 g for SensorUnit::kG [m/s^2]
  int imu = 0;                                ///< which IMU of a multi-IMU file (id gets "#imuN"); 0 = single IMU
  /// 1-based columns of raw counts that are not read (the other IMU's) but must still be int16:
  /// a malformed file is refused whichever IMU is asked for.
  std::vector<std::size_t> checked_count_columns;
  std::vector<LabelColumn> labels;  ///< stance label columns, each read as 0 or 1
  double nominal_rate_hz = 0.0;     ///< the sensor's nominal rate; 0 = unknown
  /// Algorithm defaults for recordings in this format (key, value in the field unit), applied
  /// before the user's settings, e.g. the integration step of the nominal rate.
  std::vector<std::pair<std::string, std::string>> algorithm_settings;
};

/// The step, timestamps and alignment window `f` states for its recordings: its settings dt,
/// time.use_timestamps and alignment.seconds (SI seconds), the step else 1 / nominal rate.
/// Throws std::invalid_argument naming the format and the key for a value that is not one.
engine::RecordingFacts recording_facts(const CsvFormat& f);

/// The prototype's file (shared/datasets/iez/README.md): no header, 13 columns t_ms and
/// ax ay az gx gy gz of IMU 1 then 2 as raw counts, ranges from the configuration.
CsvFormat iez_format(int imu);
/// x-io NGIMU export (shared/datasets/xio/README.md): header, time [s], gyro [deg/s], accel [g].
CsvFormat xio_format();
/// Plain SI with a header naming t, ax, ay, az, gx, gy, gz in any order (extra columns ignored).
CsvFormat si_format();
/// "iez", "xio", "si"; nullopt otherwise.
std::optional<CsvFormat> builtin_format(std::string_view name, int imu);
/// The built-in whose header the first non-blank line matches, else iez (no header).
CsvFormat detect_format(std::string_view text, int imu);

/// An inconsistent description (a name without a header, a unit on the wrong sensor, ...);
/// empty when it is usable.
std::string format_problem(const CsvFormat& f);

/// Reads the text of a file with `f`; `name` is used in errors (InputError file:line).
/// `config` gives the ranges of count columns without their own range.
Recording read_csv(std::string_view text, const std::string& name, const CsvFormat& f,
                   std::optional<engine::RangeConfig> config = std::nullopt);

}  // namespace pdr::datasets
