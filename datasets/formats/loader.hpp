#pragma once
// One entry point for reading a recording from a file, whatever its format.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/formats/csv_format.hpp"
#include "datasets/recording.hpp"

namespace pdr::datasets {

/// The catalog's field datasets (kGdin, kGaitmap, kFgo) load their ground truth beside the IMU
/// series (datasets/formats/catalog_formats.hpp); kIez knows the circuit's length, kXio its closed loop.
/// kPyshoeVicon: PyShoe's MAT v5 trials (datasets/formats/pyshoe_vicon.hpp); kAuto picks it for *.mat.
enum class FileFormat { kAuto, kIez, kSi, kXio, kGdin, kGaitmap, kFgo, kPyshoeVicon };

struct LoadOptions {
  FileFormat format = FileFormat::kAuto;
  std::optional<CsvFormat> csv_format;  ///< a description (e.g. a user's file); overrides `format`
  int imu = 1;                          ///< prototype files hold two IMUs; gaitmap: 1 left, 2 right foot
  /// "left" or "right" instead of `imu`, for formats that know their feet (gaitmap: the IMU;
  /// fgo: must be the foot its file name says); empty = use `imu`. Other formats: InputError.
  std::string foot;
  std::optional<engine::RangeConfig> config;  ///< overrides the file name's configuration
  std::optional<double> true_length_m;        ///< D_T; the circuit's 22.1 m otherwise
  bool strict_timestamps = false;  ///< time going back or jumping is an error, not a warning (timestamps.hpp)
};

/// The description `o` selects for a file with this text (kAuto: detect_format).
CsvFormat resolve_format(std::string_view text, const LoadOptions& o);

/// The CSV formats whose columns the header of `text` holds (parse_file_format's names, in the
/// order iez, si, xio, gdin, gaitmap, fgo): iez for a first line of numbers (no header), the
/// others when every column they read is in their header (gaitmap: its two header rows joined).
/// load_with_format's kAuto reads a text file with the one that fits and names them when none
/// or several do.
std::vector<std::string> formats_matching(std::string_view text);

/// Reads with resolve_format; raw counts without their own range take the configuration from
/// `config` or else the file name conf-<a1><g1><a2><g2>-...
Recording load_recording(const std::string& path, const LoadOptions& options = {});

/// The recording and the description it was read with (its nominal rate, algorithm defaults).
struct LoadedRecording {
  Recording recording;
  CsvFormat format;
};
/// How recordings read in `format_name` (a built-in name or a format file) are told apart
/// when a dataset reads `imus` sensors of each file (recording_id).
SensorNaming sensor_naming(const std::string& format_name, std::size_t imus);

LoadedRecording load_with_format(const std::string& path, const LoadOptions& options = {});

/// "iez", "si", "xio", "gdin", "gaitmap", "fgo", "pyshoe-vicon", "auto"; nullopt for anything else.
std::optional<FileFormat> parse_file_format(const std::string& name);

}  // namespace pdr::datasets
