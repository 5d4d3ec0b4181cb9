#include "datasets/formats/csv_format.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"
#include "engine/ins/mpu6050.hpp"

namespace pdr::datasets {

namespace {

constexpr std::array<const char*, 3> kAxis{"x", "y", "z"};

Column numbered(std::size_t n) { return Column{"", n, 1.0}; }

AxisColumns numbered_axes(std::size_t first, SensorUnit unit) {
  return AxisColumns{{numbered(first), numbered(first + 1), numbered(first + 2)}, unit, std::nullopt};
}

std::string label(const Column& c) {
  return c.name.empty() ? "column " + std::to_string(c.number) : "column '" + c.name + "'";
}

double time_scale(TimeUnit u) {
  switch (u) {
    case TimeUnit::kMilliseconds:
      return 1e-3;
    case TimeUnit::kMicroseconds:
      return 1e-6;
    case TimeUnit::kSeconds:
    case TimeUnit::kSamples:
      break;
  }
  return 1.0;
}

/// SI value = field * factor (not used for counts, converted as docs/methods/mpu6050.md s2).
double unit_factor(SensorUnit u, double g) {
  switch (u) {
    case SensorUnit::kG:
      return g;
    case SensorUnit::kDegps:
      return engine::kPi / 180.0;
    case SensorUnit::kMps2:
    case SensorUnit::kRadps:
    case SensorUnit::kCounts:
      break;
  }
  return 1.0;
}

/// One sensor axis resolved to a field index, with everything the row loop needs.
struct AxisReader {
  std::size_t field = 0;
  double sign = 1.0;
  std::string what;  ///< "accel x (column 2)" for messages
};

/// Parses one axis field of a row to SI; counts are range-checked and clipping reported.
struct GroupReader {
  std::array<AxisReader, 3> axes;
  bool counts = false, accel = false;
  int range = 0;
  double factor = 1.0;

  /// Writes v (SI) and returns whether any axis was saturated.
  bool read(const std::vector<std::string_view>& fields, const std::string& file, std::size_t line, engine::Vec3& v,
            std::array<std::size_t, 3>& clipped_axis) const {
    bool clipped = false;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& a = axes[i];
      const auto ii = static_cast<Eigen::Index>(i);
      if (!counts) {
        v[ii] = a.sign * (parse_double(fields[a.field], file, line, a.what) * factor);
        continue;
      }
      const std::int64_t c = parse_int(fields[a.field], file, line, a.what);
      if (c < engine::kCountMin || c > engine::kCountMax)
        throw InputError(file, line, a.what + " = " + std::to_string(c) + " is outside the int16 range of a raw count");
      const double x = static_cast<double>(c);
      v[ii] = a.sign * (accel ? engine::accel_counts_to_mps2(x, range) : engine::gyro_counts_to_radps(x, range));
      if (engine::is_saturated(static_cast<int>(c))) {
        ++clipped_axis[i];
        clipped = true;
      }
    }
    return clipped;
  }
};

bool looks_numeric(std::string_view line) {
  const char c = line.front();
  return c == '-' || c == '+' || c == '.' || (c >= '0' && c <= '9');
}

}  // namespace

CsvFormat iez_format(int imu) {
  CsvFormat f;
  f.name = "iez";
  f.columns = 13;
  f.time = numbered(1);
  f.time_unit = TimeUnit::kMilliseconds;
  const std::size_t first = imu == 2 ? 8 : 2;
  f.accel = numbered_axes(first, SensorUnit::kCounts);
  f.gyro = numbered_axes(first + 3, SensorUnit::kCounts);
  f.imu = imu;
  const std::size_t other = imu == 2 ? 2 : 8;
  for (std::size_t c = other; c < other + 6; ++c) f.checked_count_columns.push_back(c);
  f.nominal_rate_hz = 100.0;  // the reference integrates with a fixed 0.01 s
  return f;
}

CsvFormat xio_format() {
  CsvFormat f;
  f.name = "xio";
  f.header = true;
  f.time = column_named("Time (s)");
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string axis(1, static_cast<char>('X' + i));
    f.gyro.axes[i] = column_named("Gyroscope " + axis + " (deg/s)");
    f.accel.axes[i] = column_named("Accelerometer " + axis + " (g)");
  }
  f.gyro.unit = SensorUnit::kDegps;
  f.accel.unit = SensorUnit::kG;
  // 1 g = 9.81 m/s^2, the value the engine removes as gravity (kReferenceGravity): a rest
  // reading of 1 g then leaves no spurious vertical acceleration.
  f.g_mps2 = engine::kReferenceGravity;
  f.nominal_rate_hz = 400.0;
  // 400 Hz with uneven steps (0 to 17.6 ms, duplicated rows): integrate with the timestamps,
  // and give the alignment and the detector window in seconds so they span the same time as
  // the reference's 200 and 10 samples at 100 Hz.
  f.algorithm_settings = {
      {"dt", "0.0025"}, {"time.use_timestamps", "true"}, {"alignment.seconds", "2"}, {"stance.window_s", "0.1"}};
  return f;
}

CsvFormat si_format() {
  CsvFormat f;
  f.name = "si";
  f.header = true;
  f.time = column_named("t");
  for (std::size_t i = 0; i < 3; ++i) {
    f.accel.axes[i] = column_named(std::string("a") + kAxis[i]);
    f.gyro.axes[i] = column_named(std::string("g") + kAxis[i]);
  }
  return f;
}

std::optional<CsvFormat> builtin_format(std::string_view name, int imu) {
  if (name == "iez") return iez_format(imu);
  if (name == "xio") return xio_format();
  if (name == "si") return si_format();
  return std::nullopt;
}

CsvFormat detect_format(std::string_view text, int imu) {
  std::optional<std::string_view> first;
  for_each_line(text, [&](std::size_t, std::string_view line) {
    if (!first) first = line;
  });
  if (!first || looks_numeric(*first)) return iez_format(imu);
  const auto fields = split_fields(*first, ',');
  const auto has = [&](const Column& c) { return std::find(fields.begin(), fields.end(), c.name) != fields.end(); };
  for (const auto& f : {xio_format(), si_format()}) {
    bool all = has(f.time);
    for (const auto& c : f.accel.axes) all = all && has(c);
    for (const auto& c : f.gyro.axes) all = all && has(c);
    if (all) return f;
  }
  return si_format();  // its error then names the missing columns
}

std::string format_problem(const CsvFormat& f) {
  if (f.delimiter == '\n' || f.delimiter == '\r' || f.delimiter == '"' || f.delimiter == '\0')
    return "the delimiter must be one printable character other than a quote";
  const auto column_problem = [&](const Column& c, const std::string& what) -> std::string {
    if (c.name.empty() && c.number == 0) return what + ": no column given (a 1-based number or a header name)";
    if (!c.name.empty() && !f.header) return what + " names column '" + c.name + "' but the format has no header";
    if (c.name.empty() && f.columns > 0 && c.number > f.columns)
      return what + ": column " + std::to_string(c.number) + " beyond the " + std::to_string(f.columns) + " columns";
    if (c.sign != 1.0 && c.sign != -1.0) return what + ": sign must be 1 or -1";
    return "";
  };
  for (const auto c : f.checked_count_columns)
    if (auto p = column_problem(numbered(c), "checked counts"); !p.empty()) return p;
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    const auto& l = f.labels[i];
    if (l.name.empty()) return "a stance label column needs a name";
    for (std::size_t j = 0; j < i; ++j)
      if (f.labels[j].name == l.name) return "stance labels '" + l.name + "' are given twice";
    if (auto p = column_problem(l.column, "stance labels '" + l.name + "'"); !p.empty()) return p;
    if (l.column.sign != 1.0) return "stance labels '" + l.name + "': a label column has no sign";
  }
  if (auto p = column_problem(f.time, "time"); !p.empty()) return p;
  for (const auto* g : {&f.accel, &f.gyro}) {
    const bool accel = g == &f.accel;
    const std::string sensor = accel ? "accel" : "gyro";
    for (std::size_t i = 0; i < 3; ++i)
      if (auto p = column_problem(g->axes[i], sensor + " " + kAxis[i]); !p.empty()) return p;
    const bool fits =
        g->unit == SensorUnit::kCounts || (accel ? g->unit == SensorUnit::kMps2 || g->unit == SensorUnit::kG
                                                 : g->unit == SensorUnit::kRadps || g->unit == SensorUnit::kDegps);
    if (!fits) return sensor + ": unit is not one of " + (accel ? "m/s^2, g, counts" : "rad/s, deg/s, counts");
    if (g->range && g->unit != SensorUnit::kCounts) return sensor + ": a range applies to counts only";
    if (g->range && (*g->range < 0 || *g->range > 3)) return sensor + ": range index must be 0..3";
  }
  if (!(f.g_mps2 > 0.0) || !std::isfinite(f.g_mps2)) return "g must be a positive number of m/s^2";
  if (!(f.nominal_rate_hz >= 0.0) || !std::isfinite(f.nominal_rate_hz)) return "nominal rate must be >= 0 Hz";
  if (f.imu < 0) return "imu must be >= 0";
  if (f.time_unit == TimeUnit::kSamples && !(f.nominal_rate_hz > 0.0)) return "time in samples needs a nominal rate";
  if (f.header && f.header_rows < 1) return "a header has at least one row";
  return "";
}

Recording read_csv(std::string_view text, const std::string& name, const CsvFormat& f,
                   std::optional<engine::RangeConfig> config) {
  if (const auto p = format_problem(f); !p.empty()) throw std::invalid_argument("format " + f.name + ": " + p);
  const bool needs_config =
      (f.accel.unit == SensorUnit::kCounts && !f.accel.range) || (f.gyro.unit == SensorUnit::kCounts && !f.gyro.range);
  if (needs_config && !config)
    throw InputError(name, 0, "raw counts need a range configuration: give it explicitly (e.g. --config C33)");

  Recording r;
  r.source = name;
  r.id = recording_id(name, f.imu, f.imu > 0 ? SensorNaming::kImuNumber : SensorNaming::kSingle);
  r.imu = std::max(f.imu, 1);
  r.config = config;

  AxisReader time{0, 1.0, "time (" + label(f.time) + ")"};
  std::array<GroupReader, 2> groups;  // accel, gyro
  for (std::size_t g = 0; g < 2; ++g) {
    const AxisColumns& src = g == 0 ? f.accel : f.gyro;
    auto& dst = groups[g];
    dst.accel = g == 0;
    dst.counts = src.unit == SensorUnit::kCounts;
    dst.range = src.range ? *src.range : (config ? (dst.accel ? config->accel : config->gyro) : 0);
    dst.factor = unit_factor(src.unit, f.g_mps2);
    for (std::size_t i = 0; i < 3; ++i)
      dst.axes[i] = {0, src.axes[i].sign,
                     std::string(dst.accel ? "accel " : "gyro ") + kAxis[i] + " (" + label(src.axes[i]) + ")"};
  }
  // Field indices once the header (if any) is known.
  std::size_t need = 0;
  const auto resolve = [&](const Column& c, AxisReader& a, const std::vector<std::string_view>* header,
                           std::size_t line) {
    if (c.name.empty()) {
      a.field = c.number - 1;
    } else {
      const auto it = std::find(header->begin(), header->end(), c.name);
      if (it == header->end()) {
        // A header split into one field was most likely written with another delimiter: say which was tried.
        const std::string tried = f.delimiter == '\t' ? "\"\\t\" (tab)" : "'" + std::string(1, f.delimiter) + "'";
        throw InputError(
            name, line,
            "header lacks " + label(c) +
                (header->size() == 1 ? "; the header is one field when split at " + tried +
                                           ": is the file delimited by another character? (delimiter: in the format)"
                                     : ""));
      }
      a.field = static_cast<std::size_t>(it - header->begin());
    }
    need = std::max(need, a.field + 1);
  };
  std::vector<AxisReader> label_readers(f.labels.size());
  std::vector<std::vector<std::uint8_t>*> label_values;
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    label_readers[i].what = "stance labels '" + f.labels[i].name + "' (" + label(f.labels[i].column) + ")";
    label_values.push_back(&r.labels[f.labels[i].name]);
  }
  const auto resolve_all = [&](const std::vector<std::string_view>* header, std::size_t line) {
    resolve(f.time, time, header, line);
    for (std::size_t i = 0; i < f.labels.size(); ++i) resolve(f.labels[i].column, label_readers[i], header, line);
    for (std::size_t i = 0; i < 3; ++i) {
      resolve(f.accel.axes[i], groups[0].axes[i], header, line);
      resolve(f.gyro.axes[i], groups[1].axes[i], header, line);
    }
  };
  if (!f.header) resolve_all(nullptr, 0);
  std::vector<AxisReader> checked;
  for (const auto c : f.checked_count_columns) {
    checked.push_back({c - 1, 1.0, label(numbered(c))});
    need = std::max(need, c);
  }

  std::size_t skipped = 0, expected = f.columns;
  bool have_header = !f.header;
  const double t_scale = f.time_unit == TimeUnit::kSamples ? 1.0 / f.nominal_rate_hz : time_scale(f.time_unit);
  std::vector<std::string> header_names;  // joined over header_rows
  std::size_t header_seen = 0;
  r.samples.reserve(text.size() / 48);
  for_each_line(text, [&](std::size_t line, std::string_view s) {
    if (skipped < f.skip_lines) {
      ++skipped;
      return;
    }
    const auto fields = split_fields(s, f.delimiter);
    if (!have_header) {
      if (header_seen > 0 && fields.size() != header_names.size())
        throw InputError(name, line,
                         "header row " + std::to_string(header_seen + 1) + " has " + std::to_string(fields.size()) +
                             " columns, row 1 has " + std::to_string(header_names.size()));
      header_names.resize(fields.size());
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (header_seen > 0) header_names[i].push_back('/');
        header_names[i].append(fields[i]);
      }
      if (++header_seen < f.header_rows) return;
      const std::vector<std::string_view> joined(header_names.begin(), header_names.end());
      resolve_all(&joined, line);
      if (expected == 0) expected = fields.size();
      have_header = true;
      return;
    }
    if (expected > 0 && fields.size() != expected)
      throw InputError(name, line,
                       "expected " + std::to_string(expected) + " columns, found " + std::to_string(fields.size()));
    if (fields.size() < need)
      throw InputError(
          name, line, "expected at least " + std::to_string(need) + " columns, found " + std::to_string(fields.size()));
    engine::ImuSample m;
    m.t_s = parse_double(fields[time.field], name, line, time.what) * t_scale;
    r.clipped.accel_samples += groups[0].read(fields, name, line, m.b_f, r.clipped.accel_axis);
    r.clipped.gyro_samples += groups[1].read(fields, name, line, m.b_omega, r.clipped.gyro_axis);
    for (const auto& a : checked) {
      const std::int64_t c = parse_int(fields[a.field], name, line, a.what);
      if (c < engine::kCountMin || c > engine::kCountMax)
        throw InputError(name, line, a.what + " = " + std::to_string(c) + " is outside the int16 range of a raw count");
    }
    for (std::size_t i = 0; i < label_readers.size(); ++i) {
      const auto& a = label_readers[i];
      const std::int64_t v = parse_int(fields[a.field], name, line, a.what);
      if (v != 0 && v != 1)
        throw InputError(name, line, a.what + " must be 0 or 1 (1 = at rest), got " + std::to_string(v));
      label_values[i]->push_back(static_cast<std::uint8_t>(v));
    }
    r.samples.push_back(m);
  });
  if (!have_header) throw InputError(name, 0, "empty file: no header and no data rows");
  if (r.samples.empty()) throw InputError(name, 0, f.header ? "header only: no data rows" : "no data rows");
  return r;
}

engine::RecordingFacts recording_facts(const CsvFormat& f) {
  engine::RecordingFacts facts;
  if (f.nominal_rate_hz > 0.0) facts.nominal_dt_s = 1.0 / f.nominal_rate_hz;
  const auto bad = [&](const std::string& key, const std::string& value, const char* wants) {
    return std::invalid_argument("format " + f.name + ": " + key + " needs " + wants + ", got '" + value + "'");
  };
  const auto seconds = [&](const std::string& key, const std::string& value) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || ptr != value.data() + value.size() || !std::isfinite(v) || v < 0.0)
      throw bad(key, value, "a number of seconds >= 0");
    return v;
  };
  for (const auto& [key, value] : f.algorithm_settings) {
    if (key == "dt") {
      facts.nominal_dt_s = seconds(key, value);
      if (!(*facts.nominal_dt_s > 0.0)) throw bad(key, value, "a step > 0 s");
    } else if (key == "alignment.seconds") {
      facts.alignment_seconds = seconds(key, value);
    } else if (key == "time.use_timestamps") {
      if (value == "true" || value == "1")
        facts.use_timestamps = true;
      else if (value == "false" || value == "0")
        facts.use_timestamps = false;
      else
        throw bad(key, value, "true or false");
    }
  }
  return facts;
}

}  // namespace pdr::datasets
