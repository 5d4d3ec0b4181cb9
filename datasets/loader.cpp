#include "datasets/loader.hpp"

#include <filesystem>
#include <iostream>

#include "datasets/csv_text.hpp"
#include "datasets/iez_csv.hpp"
#include "datasets/input_error.hpp"
#include "datasets/pyshoe_vicon.hpp"
#include "datasets/timestamps.hpp"

namespace pdr::datasets {

CsvFormat resolve_format(std::string_view text, const LoadOptions& o) {
  if (o.csv_format) return *o.csv_format;
  switch (o.format) {
    case FileFormat::kIez: return iez_format(o.imu);
    case FileFormat::kSi: return si_format();
    case FileFormat::kXio: return xio_format();
    case FileFormat::kPyshoeVicon: return pyshoe_vicon_format();
    case FileFormat::kAuto: break;
  }
  return detect_format(text, o.imu);
}

LoadedRecording load_with_format(const std::string& path, const LoadOptions& o) {
  if (o.imu != 1 && o.imu != 2) throw InputError(path, 0, "IMU must be 1 or 2, got " + std::to_string(o.imu));
  const bool mat = !o.csv_format && (o.format == FileFormat::kPyshoeVicon ||
                                      (o.format == FileFormat::kAuto && std::filesystem::path(path).extension() == ".mat"));
  if (mat) {  // a MAT file, not text
    LoadedRecording out{read_pyshoe_vicon(path), pyshoe_vicon_format()};
    if (o.true_length_m) out.recording.true_length_m = *o.true_length_m;
    return out;
  }
  const std::string text = read_text_file(path);
  const CsvFormat format = resolve_format(text, o);
  const bool counts_need_config = (format.accel.unit == SensorUnit::kCounts && !format.accel.range) ||
                                  (format.gyro.unit == SensorUnit::kCounts && !format.gyro.range);
  auto config = o.config;
  if (!config && counts_need_config) {
    config = config_from_filename(path, format.imu > 0 ? format.imu : 1);
    if (!config)
      throw InputError(path, 0, "the file name does not start with conf-<a1><g1><a2><g2>; give the configuration explicitly (e.g. --config C33)");
  }
  LoadedRecording out{read_csv(text, path, format, config), format};
  if (const auto w = timestamp_warning(out.recording, text, format, o.strict_timestamps))
    std::cerr << "pdrbench: warning: " + *w + "\n";
  if (o.true_length_m) out.recording.true_length_m = *o.true_length_m;
  return out;
}

Recording load_recording(const std::string& path, const LoadOptions& o) {
  return load_with_format(path, o).recording;
}

std::optional<FileFormat> parse_file_format(const std::string& name) {
  if (name == "auto") return FileFormat::kAuto;
  if (name == "iez") return FileFormat::kIez;
  if (name == "si") return FileFormat::kSi;
  if (name == "xio") return FileFormat::kXio;
  if (name == "pyshoe-vicon") return FileFormat::kPyshoeVicon;
  return std::nullopt;
}

}  // namespace pdr::datasets
