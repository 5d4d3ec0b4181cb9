#include "datasets/formats/loader.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "datasets/formats/csv_text.hpp"
#include "datasets/formats/catalog_formats.hpp"
#include "datasets/formats/iez_csv.hpp"
#include "datasets/input_error.hpp"
#include "datasets/formats/pyshoe_vicon.hpp"
#include "datasets/formats/timestamps.hpp"

namespace pdr::datasets {

CsvFormat resolve_format(std::string_view text, const LoadOptions& o) {
  if (o.csv_format) return *o.csv_format;
  switch (o.format) {
    case FileFormat::kIez:
      return iez_format(o.imu);
    case FileFormat::kSi:
      return si_format();
    case FileFormat::kXio:
      return xio_format();
    case FileFormat::kGdin:
      return gdin_format(text, "the gdin header");
    case FileFormat::kGaitmap:
      return gaitmap_format(o.imu);
    case FileFormat::kFgo:
      return fgo_format();
    case FileFormat::kPyshoeVicon:
      return pyshoe_vicon_format();
    case FileFormat::kAuto:
      break;
  }
  return detect_format(text, o.imu);
}

namespace {

namespace fs = std::filesystem;

/// The header's column names as read_csv resolves them: the first `header_rows` lines after the
/// skipped ones, a column's cells joined by "/".
std::vector<std::string> header_names(std::string_view text, const CsvFormat& f) {
  std::vector<std::string> names;
  std::size_t seen = 0, skipped = 0;
  for_each_line(text, [&](std::size_t, std::string_view line) {
    if (skipped < f.skip_lines) {
      ++skipped;
      return;
    }
    if (seen >= f.header_rows) return;
    const auto fields = split_fields(line, f.delimiter);
    if (seen++ == 0)
      names.assign(fields.begin(), fields.end());
    else
      for (std::size_t i = 0; i < names.size() && i < fields.size(); ++i) {
        names[i].push_back('/');
        names[i].append(fields[i]);
      }
  });
  return names;
}

bool header_fits(std::string_view text, const CsvFormat& f) {
  const auto names = header_names(text, f);
  const auto has = [&](const Column& c) {
    return c.name.empty() ? c.number <= names.size() : std::find(names.begin(), names.end(), c.name) != names.end();
  };
  bool all = has(f.time);
  for (const auto* g : {&f.accel, &f.gyro})
    for (const auto& c : g->axes) all = all && has(c);
  return all;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string sibling(const std::string& path, const std::string& name) {
  const auto p = (fs::path(path).parent_path() / name).string();
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw InputError(path, 0, "its ground truth " + p + " does not exist");
  return p;
}

/// The ground truth each catalog format keeps beside its IMU files (catalog_formats.hpp), and
/// the walk's true length D_T from it.
void attach_truth(Recording& r, FileFormat f, const std::string& path, int imu) {
  const double end_s = r.samples.back().t_s;
  switch (f) {
    case FileFormat::kIez:  // the course's length comes from the dataset (configs/datasets/iez.yaml)
      if (r.true_length_m) r.truth = LengthTruth{*r.true_length_m, true};
      return;
    case FileFormat::kXio:
      r.truth = ClosedLoopTruth{};
      return;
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
      r.id = recording_id(path, imu, sensor_naming("gaitmap", 2));
      r.truth = std::move(t);
      return;
    }
    case FileFormat::kFgo: {
      const auto name = fs::path(path).filename().string();
      const bool left = name.find("Left") != std::string::npos, right = name.find("Right") != std::string::npos;
      if (left == right)
        throw InputError(path, 0, "an fgo IMU file names its foot: imuMeasLeft.csv or imuMeasRight.csv");
      const auto gt = sibling(path, "positionGt.csv");
      auto t = read_fgo_truth(gt, left ? "left" : "right");
      if (t.pos_m.size() < r.samples.size())
        throw InputError(gt, 0,
                         "ground truth has " + std::to_string(t.pos_m.size()) + " rows, fewer than the " +
                             std::to_string(r.samples.size()) + " IMU samples of " + path +
                             " it must match one to one");
      t.pos_m.resize(r.samples.size());
      t.t_s.resize(r.samples.size());
      r.true_length_m = horizontal_path_length(t.pos_m);
      r.truth = std::move(t);
      return;
    }
    case FileFormat::kAuto:
    case FileFormat::kSi:
    case FileFormat::kPyshoeVicon:
      return;  // its reader loads the truth with the trial
  }
}

/// LoadOptions::foot as the IMU of a format that knows its feet.
void select_foot(LoadOptions& o, const std::string& path) {
  if (o.foot != "left" && o.foot != "right")
    throw InputError(path, 0, "foot must be left or right, got '" + o.foot + "'");
  if (o.format == FileFormat::kGaitmap && !o.csv_format) {
    o.imu = o.foot == "left" ? 1 : 2;
    return;
  }
  if (o.format == FileFormat::kFgo && !o.csv_format) {  // one file per foot
    const auto name = fs::path(path).filename().string();
    if (name.find(o.foot == "left" ? "Left" : "Right") == std::string::npos)
      throw InputError(path, 0, "the " + o.foot + " foot asked for, but an fgo file names its foot: this is " + name);
    return;
  }
  throw InputError(path, 0, "this format does not know its feet (gaitmap and fgo do): give the IMU as 1 or 2");
}

// IMU 2 asked of a file that holds one: running IMU 1 instead would report a walk not asked for.
InputError one_imu(const std::string& path, const std::string& format) {
  return InputError(
      path, 0,
      "IMU 2 was asked for, but a " + format +
          " recording holds one IMU (iez and gaitmap files hold two; fgo names the foot in the file name)");
}

}  // namespace

std::vector<std::string> formats_matching(std::string_view text) {
  std::optional<std::string_view> first;
  for_each_line(text, [&](std::size_t, std::string_view line) {
    if (!first) first = line;
  });
  if (!first) return {};
  const char c = first->front();
  if (c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9')) return {"iez"};  // numbers: no header
  std::vector<std::string> out;
  if (header_fits(text, si_format())) out.emplace_back("si");
  if (header_fits(text, xio_format())) out.emplace_back("xio");
  try {
    if (header_fits(text, gdin_format(text, ""))) out.emplace_back("gdin");
  } catch (const InputError&) {  // neither gdin layout
  }
  if (header_fits(text, gaitmap_format(1)) && header_fits(text, gaitmap_format(2))) out.emplace_back("gaitmap");
  if (header_fits(text, fgo_format())) out.emplace_back("fgo");
  return out;
}

LoadedRecording load_with_format(const std::string& path, const LoadOptions& o) {
  if (o.imu != 1 && o.imu != 2) throw InputError(path, 0, "IMU must be 1 or 2, got " + std::to_string(o.imu));
  const bool mat =
      !o.csv_format && (o.format == FileFormat::kPyshoeVicon ||
                        (o.format == FileFormat::kAuto && std::filesystem::path(path).extension() == ".mat"));
  if (mat) {  // a MAT file, not text
    if (o.imu == 2) throw one_imu(path, "pyshoe-vicon");
    LoadedRecording out{read_pyshoe_vicon(path), pyshoe_vicon_format()};  // D_T: the truth's own path
    out.recording.facts = recording_facts(out.format);
    if (o.true_length_m) out.recording.true_length_m = *o.true_length_m;
    return out;
  }
  const std::string text = read_text_file(path);
  LoadOptions chosen = o;
  if (o.format == FileFormat::kAuto && !o.csv_format) {
    auto fits = formats_matching(text);
    bool blank = true;
    for_each_line(text, [&](std::size_t, std::string_view) { blank = false; });
    if (blank) fits = {"iez"};  // no header to go by: its reader names the empty file
    if (fits.empty())
      throw InputError(path, 1,
                       "no --format: the header fits none of the formats iez (numbers, no header), si, xio, "
                       "gdin, gaitmap, fgo; name one, or a format description file");
    if (fits.size() > 1)
      throw InputError(path, 1, "no --format: the header fits formats " + joined(fits) + "; name one");
    chosen.format = *parse_file_format(fits.front());
  }
  if (!o.foot.empty()) select_foot(chosen, path);
  const CsvFormat format =
      chosen.format == FileFormat::kGdin && !o.csv_format ? gdin_format(text, path) : resolve_format(text, chosen);
  if (chosen.imu == 2 && format.imu != 2) throw one_imu(path, format.name);
  const bool counts_need_config = (format.accel.unit == SensorUnit::kCounts && !format.accel.range) ||
                                  (format.gyro.unit == SensorUnit::kCounts && !format.gyro.range);
  auto config = o.config;
  if (!config && counts_need_config) {
    config = config_from_filename(path, format.imu > 0 ? format.imu : 1);
    if (!config)
      throw InputError(path, 0,
                       "the file name does not start with conf-<a1><g1><a2><g2>; give the configuration explicitly "
                       "(e.g. --config C33)");
  }
  LoadedRecording out{read_csv(text, path, format, config), format};
  out.recording.facts = recording_facts(format);  // its step and timestamps reach every algorithm
  if (const auto w = timestamp_warning(out.recording, text, format, o.strict_timestamps))
    std::cerr << "pdrbench: warning: " + *w + "\n";
  auto& rec = out.recording;
  if (o.true_length_m) rec.true_length_m = *o.true_length_m;
  if (!o.csv_format) {
    attach_truth(rec, chosen.format, path, chosen.imu);
    if (o.true_length_m) rec.true_length_m = *o.true_length_m;  // the user's D_T wins over the truth's
    if (auto* l = std::get_if<LengthTruth>(&rec.truth); l && rec.true_length_m) l->length_m = *rec.true_length_m;
  }
  return out;
}

Recording load_recording(const std::string& path, const LoadOptions& o) { return load_with_format(path, o).recording; }

SensorNaming sensor_naming(const std::string& format_name, std::size_t imus) {
  if (format_name == "iez") return SensorNaming::kImuNumber;  // two IMUs in every file
  if (format_name == "gaitmap") return SensorNaming::kFoot;   // a sensor on each foot
  return imus > 1 ? SensorNaming::kImuNumber : SensorNaming::kSingle;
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
