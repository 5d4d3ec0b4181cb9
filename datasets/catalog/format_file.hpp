#pragma once
// A CSV layout described in YAML (datasets/formats/csv_format.hpp is the description; this is its one
// reader, so datasets/ stays free of yaml-cpp). Every key:
//
//   name: my_logger            # optional; the file name otherwise
//   delimiter: ","             # one character ("\t" for tabs)
//   skip_lines: 0              # non-blank lines before the header or the data
//   header: true               # the next line names the columns
//   header_rows: 2             # header lines; a name joins a column's cells with "/"
//   columns: 7                 # optional: fields every row must have
//   time: {column: "Time (s)", unit: s}                       # s | ms | us | samples (/ nominal_rate)
//   gyro: {columns: [2, 3, 4], unit: deg/s, signs: [1, -1, -1]}  # rad/s | deg/s | counts
//   accel: {columns: [5, 6, 7], unit: g, g: 9.81}             # m/s^2 | g | counts; g in m/s^2
//   labels: {zv_foot: stance}  # 0/1 columns (1 = at rest), by label name: --set stance.detector=labels
//                              # --set stance.labels=zv_foot runs on them; any other value is an error
//   imu: 0                     # which IMU of a multi-IMU file (names the recording #imuN)
//   nominal_rate: 400          # Hz
//   algorithm:                 # defaults for these recordings, field units; --set overrides
//     time.use_timestamps: false  # default true: the time column is integrated over
//     dt: 0.0025               # s; default 1 / nominal_rate when that is given
//
// A column is a 1-based number or a header name; the three columns are the body x, y, z axes,
// so order and signs remap the sensor's axes. counts take `range: 0..3` (MPU-6050 range index),
// or the recording's configuration when absent. Unknown keys are errors naming file:line.
#include <string>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "datasets/formats/csv_format.hpp"
#include "datasets/formats/loader.hpp"

namespace pdr::experiments {

class YamlReader;

/// A column in YAML: a 1-based number or a header name (a format's and a truth file's).
datasets::Column read_column(const YamlReader& r, const YAML::Node& n, const std::string& what);
/// A delimiter in YAML: one character ("\t" for tabs); `what` names the key in errors.
char read_delimiter(const YamlReader& r, const YAML::Node& n, const std::string& what);

datasets::CsvFormat parse_format_yaml(const std::string& text, const std::string& file);
datasets::CsvFormat read_format_file(const std::string& path);

/// --format: "auto", a built-in name (iez, xio, si) or the path of a description file.
/// Throws std::invalid_argument for anything else.
void select_format(const std::string& name_or_path, datasets::LoadOptions& o);

}  // namespace pdr::experiments
