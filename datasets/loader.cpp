#include "datasets/loader.hpp"

#include "datasets/csv_text.hpp"
#include "datasets/iez_csv.hpp"
#include "datasets/input_error.hpp"
#include "datasets/si_csv.hpp"

namespace pdr::datasets {

namespace {
bool looks_like_si_header(std::string_view text) {
  bool result = false, seen = false;
  for_each_line(text, [&](std::size_t, std::string_view line) {
    if (seen) return;
    seen = true;
    const char c = line.front();
    result = !(c == '-' || c == '+' || (c >= '0' && c <= '9'));
  });
  return result;
}
}  // namespace

Recording load_recording(const std::string& path, const LoadOptions& o) {
  const std::string text = read_text_file(path);
  FileFormat format = o.format;
  if (format == FileFormat::kAuto) format = looks_like_si_header(text) ? FileFormat::kSi : FileFormat::kIez;
  Recording r;
  if (format == FileFormat::kSi) {
    r = parse_si_csv(text, path);
    r.config = o.config;
  } else {
    if (o.imu != 1 && o.imu != 2) throw InputError(path, 0, "IMU must be 1 or 2, got " + std::to_string(o.imu));
    auto config = o.config ? o.config : config_from_filename(path, o.imu);
    if (!config)
      throw InputError(path, 0, "the file name does not start with conf-<a1><g1><a2><g2>; give the configuration explicitly (e.g. --config C33)");
    r = to_recording(parse_iez_csv(text, path), o.imu, *config, path);
  }
  if (o.true_length_m) r.true_length_m = *o.true_length_m;
  return r;
}

std::optional<FileFormat> parse_file_format(const std::string& name) {
  if (name == "auto") return FileFormat::kAuto;
  if (name == "iez") return FileFormat::kIez;
  if (name == "si") return FileFormat::kSi;
  return std::nullopt;
}

}  // namespace pdr::datasets
