#include "datasets/catalog/format_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"
#include "datasets/catalog/yaml_reader.hpp"

namespace pdr::experiments {

/// A 1-based column number, or a header name for anything that is not a whole number.
datasets::Column read_column(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) r.fail(n, what + ": a column is a 1-based number or a header name");
  datasets::Column c;
  long long number = 0;
  if (YAML::convert<long long>::decode(n, number)) {
    if (number < 1) r.fail(n, what + ": column numbers start at 1, got " + n.Scalar());
    c.number = static_cast<std::size_t>(number);
  } else {
    c.name = n.Scalar();
  }
  return c;
}

char read_delimiter(const YamlReader& r, const YAML::Node& n, const std::string& what) {
  const auto s = r.as<std::string>(n, what);
  if (s.size() != 1) r.fail(n, what + " must be one character, got '" + s + "'");
  return s[0];
}

namespace {

using datasets::SensorUnit;

using Reader = YamlReader;

SensorUnit sensor_unit(const Reader& r, const YAML::Node& n, bool accel) {
  const auto u = r.as<std::string>(n, "unit");
  if (accel && (u == "m/s^2" || u == "m/s2")) return SensorUnit::kMps2;
  if (accel && u == "g") return SensorUnit::kG;
  if (!accel && u == "rad/s") return SensorUnit::kRadps;
  if (!accel && u == "deg/s") return SensorUnit::kDegps;
  if (u == "counts") return SensorUnit::kCounts;
  r.fail(n, std::string(accel ? "accel" : "gyro") + ": unknown unit '" + u + "' (" +
                (accel ? "m/s^2, g, counts" : "rad/s, deg/s, counts") + ")");
}

void read_axes(const Reader& r, const YAML::Node& n, bool accel, datasets::CsvFormat& f) {
  const std::string what = accel ? "accel" : "gyro";
  if (!n) r.fail(YAML::Node(), "missing " + what);
  if (accel)
    r.keys(n, what, {"columns", "unit", "signs", "range", "g"});
  else
    r.keys(n, what, {"columns", "unit", "signs", "range"});
  auto& g = accel ? f.accel : f.gyro;
  const auto& cols = n["columns"];
  if (!cols || !cols.IsSequence() || cols.size() != 3)
    r.fail(cols ? cols : n, what + ".columns must list 3 columns (x, y, z)");
  for (std::size_t i = 0; i < 3; ++i) g.axes[i] = read_column(r, cols[i], what + ".columns");
  if (!n["unit"]) r.fail(n, what + " needs a unit");
  g.unit = sensor_unit(r, n["unit"], accel);
  if (const auto& signs = n["signs"]) {
    if (!signs.IsSequence() || signs.size() != 3) r.fail(signs, what + ".signs must list 3 signs (1 or -1)");
    for (std::size_t i = 0; i < 3; ++i) {
      const auto s = r.as<int>(signs[i], what + ".signs");
      if (s != 1 && s != -1) r.fail(signs[i], what + ".signs: a sign is 1 or -1, got " + signs[i].Scalar());
      g.axes[i].sign = s;
    }
  }
  if (const auto& range = n["range"]) {
    if (g.unit != SensorUnit::kCounts) r.fail(range, what + ".range applies to unit counts only");
    const auto v = r.as<int>(range, what + ".range");
    if (v < 0 || v > 3) r.fail(range, what + ".range is an MPU-6050 range index 0..3, got " + range.Scalar());
    g.range = v;
  }
  if (const auto& gn = n["g"]) {
    f.g_mps2 = r.as<double>(gn, "accel.g");
    if (!(f.g_mps2 > 0.0) || !std::isfinite(f.g_mps2)) r.fail(gn, "accel.g must be a positive number of m/s^2");
  }
}

}  // namespace

datasets::CsvFormat parse_format_yaml(const std::string& text, const std::string& file) {
  const Reader r(file, text);
  const YAML::Node root = r.load(text);
  if (!root.IsMap()) throw datasets::InputError(file, 1, "a format description is a map with time, accel, gyro, ...");
  r.keys(root, "the format description",
         {"name", "delimiter", "skip_lines", "header", "header_rows", "columns", "time", "accel", "gyro", "labels",
          "imu", "nominal_rate", "algorithm"});
  datasets::CsvFormat f;
  f.name = root["name"] ? r.as<std::string>(root["name"], "name") : std::filesystem::path(file).stem().string();
  if (const auto& d = root["delimiter"]) f.delimiter = read_delimiter(r, d, "delimiter");
  if (root["skip_lines"]) f.skip_lines = r.count(root["skip_lines"], "skip_lines");
  if (root["header"]) f.header = r.as<bool>(root["header"], "header");
  if (root["header_rows"]) f.header_rows = r.count(root["header_rows"], "header_rows");
  if (root["columns"]) f.columns = r.count(root["columns"], "columns");
  const auto& t = root["time"];
  if (!t) throw datasets::InputError(file, 1, "missing time: {column: ..., unit: s|ms|us}");
  r.keys(t, "time", {"column", "unit"});
  if (!t["column"]) r.fail(t, "time needs a column");
  f.time = read_column(r, t["column"], "time.column");
  if (const auto& u = t["unit"]) {
    const auto s = r.as<std::string>(u, "time.unit");
    if (s == "s")
      f.time_unit = datasets::TimeUnit::kSeconds;
    else if (s == "ms")
      f.time_unit = datasets::TimeUnit::kMilliseconds;
    else if (s == "us")
      f.time_unit = datasets::TimeUnit::kMicroseconds;
    else if (s == "samples")
      f.time_unit = datasets::TimeUnit::kSamples;  // divided by nominal_rate
    else
      r.fail(u, "time.unit: unknown unit '" + s + "' (s, ms, us, samples)");
  }
  if (!root["accel"] || !root["gyro"]) throw datasets::InputError(file, 1, "missing accel or gyro");
  read_axes(r, root["accel"], true, f);
  read_axes(r, root["gyro"], false, f);
  if (const auto& l = root["labels"]) {
    if (!l.IsMap()) r.fail(l, "labels must be a map of label name: column (a 0/1 stance column)");
    for (const auto& kv : l) {
      const auto label = r.as<std::string>(kv.first, "labels: a label name");
      if (label.empty()) r.fail(kv.first, "labels: a label name must not be empty");
      for (const auto& known : f.labels)
        if (known.name == label) r.fail(kv.first, "labels: '" + label + "' is given twice");
      f.labels.push_back({label, read_column(r, kv.second, "labels." + label)});
    }
  }
  if (root["imu"]) f.imu = static_cast<int>(r.count(root["imu"], "imu"));
  if (const auto& rate = root["nominal_rate"]) {
    f.nominal_rate_hz = r.as<double>(rate, "nominal_rate");
    if (!(f.nominal_rate_hz > 0.0) || !std::isfinite(f.nominal_rate_hz))
      r.fail(rate, "nominal_rate must be a positive number of Hz");
  }
  if (const auto& a = root["algorithm"]) {
    if (!a.IsMap()) r.fail(a, "algorithm must be a map of parameter: value (field units)");
    for (const auto& kv : a) {
      const auto key = r.as<std::string>(kv.first, "algorithm: a key");
      f.algorithm_settings.emplace_back(key, r.as<std::string>(kv.second, key));
    }
  }
  // The file has a time column (required above): it is integrated over unless the description
  // says otherwise, and the nominal step is the nominal rate's; --set still overrides both.
  const auto states = [&](const char* key) {
    return std::any_of(f.algorithm_settings.begin(), f.algorithm_settings.end(),
                       [&](const auto& kv) { return kv.first == key; });
  };
  if (!states("time.use_timestamps")) f.algorithm_settings.emplace_back("time.use_timestamps", "true");
  if (!states("dt") && f.nominal_rate_hz > 0.0)
    f.algorithm_settings.emplace_back("dt", datasets::exact_decimal(1.0 / f.nominal_rate_hz));
  if (const auto p = datasets::format_problem(f); !p.empty()) throw datasets::InputError(file, 1, p);
  return f;
}

datasets::CsvFormat read_format_file(const std::string& path) {
  return parse_format_yaml(datasets::read_text_file(path), path);
}

void select_format(const std::string& name_or_path, datasets::LoadOptions& o) {
  if (const auto f = datasets::parse_file_format(name_or_path)) {
    o.format = *f;
    return;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(name_or_path, ec))
    throw std::invalid_argument(
        "unknown --format '" + name_or_path +
        "' (auto, iez, xio, si, gdin, gaitmap, fgo, pyshoe-vicon, or the path of a format description file)");
  o.csv_format = read_format_file(name_or_path);
}

}  // namespace pdr::experiments
