#include "datasets/loader.hpp"

#include <filesystem>
#include <iostream>

#include "datasets/csv_text.hpp"
#include "datasets/field_datasets.hpp"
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
    case FileFormat::kGdin: return gdin_format(text, "the gdin header");
    case FileFormat::kGaitmap: return gaitmap_format(o.imu);
    case FileFormat::kFgo: return fgo_format();
    case FileFormat::kPyshoeVicon: return pyshoe_vicon_format();
    case FileFormat::kAuto: break;
  }
  return detect_format(text, o.imu);
}

namespace {

namespace fs = std::filesystem;

std::string sibling(const std::string& path, const std::string& name) {
  const auto p = (fs::path(path).parent_path() / name).string();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw InputError(path, 0, "its ground truth " + p + " does not exist");
  return p;
}

/// The ground truth each field format keeps beside its IMU files (field_datasets.hpp), and
/// the walk's true length D_T from it.
void attach_truth(Recording& r, FileFormat f, const std::string& path, int imu) {
  const double end_s = r.samples.back().t_s;
  switch (f) {
    case FileFormat::kIez: r.truth = LengthTruth{r.true_length_m, true}; return;
    case FileFormat::kXio: r.truth = ClosedLoopTruth{}; return;
    case FileFormat::kGdin: {
      const auto stem = fs::path(path).stem().string();
      auto t = read_gcp_csv(sibling(path, stem + ".gcp.csv"));
      r.true_length_m = horizontal_path_length(t.pos_m);
      r.truth = std::move(t);
      return;
    }
    case FileFormat::kGaitmap: {
      const std::string foot = imu == 2 ? "R" : "L";
      const auto mocap = sibling(path, "mocap_sample.csv");
      auto t = read_gaitmap_mocap(mocap, foot);
      check_truth_covers(t, end_s, mocap);
      r.true_length_m = horizontal_path_length(t.pos_m);
      r.id = fs::path(path).filename().string() + (imu == 2 ? "#right" : "#left");
      r.truth = std::move(t);
      return;
    }
    case FileFormat::kFgo: {
      const auto name = fs::path(path).filename().string();
      const bool left = name.find("Left") != std::string::npos, right = name.find("Right") != std::string::npos;
      if (left == right) throw InputError(path, 0, "an fgo IMU file names its foot: imuMeasLeft.csv or imuMeasRight.csv");
      const auto gt = sibling(path, "positionGt.csv");
      auto t = read_fgo_truth(gt, left ? "left" : "right");
      if (t.pos_m.size() < r.samples.size())
        throw InputError(gt, 0, "ground truth has " + std::to_string(t.pos_m.size()) + " rows, fewer than the " +
                                    std::to_string(r.samples.size()) + " IMU samples of " + path + " it must match one to one");
      t.pos_m.resize(r.samples.size());
      t.t_s.resize(r.samples.size());
      r.true_length_m = horizontal_path_length(t.pos_m);
      r.truth = std::move(t);
      return;
    }
    case FileFormat::kAuto:
    case FileFormat::kSi:
    case FileFormat::kPyshoeVicon: return;  // its reader loads the truth with the trial
  }
}

// IMU 2 asked of a file that holds one: running IMU 1 instead would report a walk not asked for.
InputError one_imu(const std::string& path, const std::string& format) {
  return InputError(path, 0, "IMU 2 was asked for, but a " + format +
                                 " recording holds one IMU (iez and gaitmap files hold two; fgo names the foot in the file name)");
}

}  // namespace

LoadedRecording load_with_format(const std::string& path, const LoadOptions& o) {
  if (o.imu != 1 && o.imu != 2) throw InputError(path, 0, "IMU must be 1 or 2, got " + std::to_string(o.imu));
  const bool mat = !o.csv_format && (o.format == FileFormat::kPyshoeVicon ||
                                      (o.format == FileFormat::kAuto && std::filesystem::path(path).extension() == ".mat"));
  if (mat) {  // a MAT file, not text
    if (o.imu == 2) throw one_imu(path, "pyshoe-vicon");
    LoadedRecording out{read_pyshoe_vicon(path), pyshoe_vicon_format()};  // D_T: the truth's own path
    if (o.true_length_m) out.recording.true_length_m = *o.true_length_m;
    return out;
  }
  const std::string text = read_text_file(path);
  const CsvFormat format = o.format == FileFormat::kGdin && !o.csv_format ? gdin_format(text, path) : resolve_format(text, o);
  if (o.imu == 2 && format.imu != 2) throw one_imu(path, format.name);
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
  auto& rec = out.recording;
  if (o.true_length_m) rec.true_length_m = *o.true_length_m;
  if (!o.csv_format) {
    const auto kind = o.format != FileFormat::kAuto ? o.format : parse_file_format(format.name).value_or(FileFormat::kAuto);
    attach_truth(rec, kind, path, o.imu);
    if (o.true_length_m) rec.true_length_m = *o.true_length_m;  // the user's D_T wins over the truth's
    if (auto* l = std::get_if<LengthTruth>(&rec.truth)) l->length_m = rec.true_length_m;
  }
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
  if (name == "gdin") return FileFormat::kGdin;
  if (name == "gaitmap") return FileFormat::kGaitmap;
  if (name == "fgo") return FileFormat::kFgo;
  if (name == "pyshoe-vicon") return FileFormat::kPyshoeVicon;
  return std::nullopt;
}

}  // namespace pdr::datasets
