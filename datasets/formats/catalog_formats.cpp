#include "datasets/formats/catalog_formats.hpp"

#include <algorithm>
#include <cmath>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"

namespace pdr::datasets {

namespace {

/// Defaults every field dataset shares: a fixed step of the nominal rate (gdin walk 40's Time
/// column is irregular and the owners integrate with a fixed step; gaitmap and fgo have no
/// time column), the alignment over the standing start and a 0.1 s detector window.
void catalog_timing(CsvFormat& f, double rate_hz, double align_s) {
  f.nominal_rate_hz = rate_hz;
  char dt[32];
  std::snprintf(dt, sizeof dt, "%.10g", 1.0 / rate_hz);
  char align[32];
  std::snprintf(align, sizeof align, "%g", align_s);
  f.algorithm_settings = {{"dt", dt}, {"alignment.seconds", align}, {"stance.window_s", "0.1"}};
}

/// Rows of a CSV with a one-line header, columns found by name; calls row(line, values).
template <class F>
void read_named_csv(const std::string& path, const std::vector<std::string>& names, F&& row) {
  const std::string text = read_text_file(path);
  std::vector<std::size_t> idx;
  std::size_t width = 0;
  bool data = false;
  for_each_line(text, [&](std::size_t line, std::string_view s) {
    const auto fields = split_fields(s, ',');
    if (idx.empty()) {
      for (const auto& n : names) {
        const auto it = std::find(fields.begin(), fields.end(), n);
        if (it == fields.end()) throw InputError(path, line, "header lacks column '" + n + "'");
        idx.push_back(static_cast<std::size_t>(it - fields.begin()));
      }
      width = fields.size();
      return;
    }
    if (fields.size() != width)
      throw InputError(path, line,
                       "expected " + std::to_string(width) + " columns, found " + std::to_string(fields.size()));
    std::vector<double> v;
    for (std::size_t i = 0; i < idx.size(); ++i) v.push_back(parse_double(fields[idx[i]], path, line, names[i]));
    row(line, v);
    data = true;
  });
  if (idx.empty()) throw InputError(path, 0, "empty file: no header and no data rows");
  if (!data) throw InputError(path, 0, "header only: no data rows");
}

}  // namespace

CsvFormat gdin_format(std::string_view text, const std::string& file) {
  std::string_view first;
  for_each_line(text, [&](std::size_t, std::string_view line) {
    if (first.empty()) first = line;
  });
  const auto fields = split_fields(first, ',');
  // The device prefix ("inertial-6253.76535:") is taken from the header, not assumed.
  const auto prefix_of = [&](std::string_view suffix) -> std::optional<std::string> {
    for (const auto& f : fields)
      if (f.size() > suffix.size() && f.substr(f.size() - suffix.size()) == suffix)
        return std::string(f.substr(0, f.size() - suffix.size()));
    return std::nullopt;
  };
  CsvFormat f;
  f.header = true;
  f.time = column_named("Time");
  std::string acc, gyr;
  if (const auto p = prefix_of(":scaledAccelX")) {  // layout A, walks 31-40
    f.name = "gdin (layout A)";
    acc = *p + ":scaledAccel";
    gyr = *p + ":scaledGyro";
    f.accel.unit = SensorUnit::kG;
    f.g_mps2 = 9.8029;  // the owners' factor (own_data.py), gdin README
    catalog_timing(f, 200.0, 1.0);
  } else if (const auto q = prefix_of(":estCompensatedAccelX")) {  // layout B, walks 41-46
    f.name = "gdin (layout B)";
    acc = *q + ":estCompensatedAccel";
    gyr = *q + ":estAngularRate";
    f.accel.unit = SensorUnit::kMps2;
    catalog_timing(f, 250.0, 1.0);
  } else {
    throw InputError(file, 1,
                     "not a gdin header: no column ending in :scaledAccelX (layout A) or "
                     ":estCompensatedAccelX (layout B)");
  }
  f.gyro.unit = SensorUnit::kRadps;
  const char* axis[] = {"X", "Y", "Z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const double sign = i == 0 ? 1.0 : -1.0;  // z down -> z up: turn 180 degrees about x
    f.accel.axes[i] = column_named(acc + axis[i], sign);
    f.gyro.axes[i] = column_named(gyr + axis[i], sign);
  }
  return f;
}

CsvFormat gaitmap_format(int imu) {
  CsvFormat f;
  const std::string sensor = imu == 2 ? "right_sensor" : "left_sensor";
  f.name = "gaitmap";
  f.header = true;
  f.header_rows = 2;
  f.time = Column{"", 1, 1.0};
  f.time_unit = TimeUnit::kSamples;
  const char* axis[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    f.accel.axes[i] = column_named(sensor + "/acc_" + axis[i]);
    f.gyro.axes[i] = column_named(sensor + "/gyr_" + axis[i]);
  }
  f.accel.unit = SensorUnit::kMps2;
  f.gyro.unit = SensorUnit::kDegps;
  f.imu = imu;
  catalog_timing(f, 204.8, 0.6);  // both feet stand still for the first 0.83-0.87 s only
  return f;
}

CsvFormat fgo_format() {
  CsvFormat f;
  f.name = "fgo";
  f.header = true;
  f.time = column_named("time_index");
  f.time_unit = TimeUnit::kSamples;
  const char* axis[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i) {
    f.accel.axes[i] = column_named(std::string("acc_") + axis[i]);
    f.gyro.axes[i] = column_named(std::string("gyro_") + axis[i]);
  }
  f.accel.unit = SensorUnit::kMps2;
  f.gyro.unit = SensorUnit::kRadps;
  catalog_timing(f, 60.0, 1.0);  // still for the first 1.2 s (left) and 2.1 s (right)
  return f;
}

FootstepTruth read_gcp_csv(const std::string& path) {
  FootstepTruth t;
  t.frame = "floor frame, origin at the starting footprint, first strides along +x (gdin README)";
  read_named_csv(path, {"stride", "x_m", "y_m", "valid"}, [&](std::size_t line, const std::vector<double>& v) {
    const double expected = t.stride.empty() ? 0.0 : t.stride.back() + 1.0;
    if (v[0] != expected)
      throw InputError(path, line,
                       "stride " + std::to_string(std::llround(v[0])) + " where stride " +
                           std::to_string(std::llround(expected)) +
                           " was expected: stride numbers must run 0, 1, 2, ... without a gap");
    if (v[3] != 1.0) throw InputError(path, line, "footstep marked invalid (valid = " + std::to_string(v[3]) + ")");
    t.stride.push_back(static_cast<int>(v[0]));
    t.pos_m.emplace_back(v[1], v[2], 0.0);
  });
  return t;
}

TrajectoryTruth read_gaitmap_mocap(const std::string& path, const std::string& foot) {
  // Two header rows: marker names, then x/y/z; the first column is the 100 Hz sample number.
  const std::string text = read_text_file(path);
  const std::string marker = foot + "_TOE";
  TrajectoryTruth t;
  t.frame = "motion-capture frame, z up (gaitmap README), " + marker + " marker";
  std::vector<std::string> names;
  std::array<std::size_t, 3> col{};
  std::size_t header = 0, width = 0;
  constexpr double kRate = 100.0;  // sampling_rate_mocap, gaitmap README
  for_each_line(text, [&](std::size_t line, std::string_view s) {
    const auto fields = split_fields(s, ',');
    if (header < 2) {
      if (header == 0) {
        names.assign(fields.begin(), fields.end());
      } else {
        if (fields.size() != names.size()) throw InputError(path, line, "header rows differ in length");
        for (std::size_t a = 0; a < 3; ++a) {
          std::size_t i = 0;
          while (i < names.size() && !(names[i] == marker && fields[i] == std::string(1, char('x' + a)))) ++i;
          if (i == names.size()) throw InputError(path, line, "header lacks " + marker + " " + char('x' + a));
          col[a] = i;
        }
        width = names.size();
      }
      ++header;
      return;
    }
    if (fields.size() != width)
      throw InputError(path, line,
                       "expected " + std::to_string(width) + " columns, found " + std::to_string(fields.size()));
    const double k = parse_double(fields[0], path, line, "sample number");
    engine::Vec3 p;
    for (std::size_t a = 0; a < 3; ++a)
      p[static_cast<Eigen::Index>(a)] = parse_double(fields[col[a]], path, line, marker) * 1e-3;  // mm -> m
    t.t_s.push_back(k / kRate);
    t.pos_m.push_back(p);
  });
  if (t.pos_m.empty())
    throw InputError(path, 0, header < 2 ? "missing the two header rows" : "header only: no data rows");
  return t;
}

TrajectoryTruth read_fgo_truth(const std::string& path, const std::string& foot) {
  TrajectoryTruth t;
  t.per_imu_sample = true;
  t.frame = "motion-capture frame converted from z down to z up as (x, -y, -z) (fgo README), " + foot + " foot";
  const std::string p = "pos_" + foot + "_";
  constexpr double kRate = 60.0;  // update_rate, fgo README
  read_named_csv(path, {"time_index", p + "x", p + "y", p + "z"}, [&](std::size_t, const std::vector<double>& v) {
    t.t_s.push_back(v[0] / kRate);
    t.pos_m.emplace_back(v[1], -v[2], -v[3]);
  });
  return t;
}

void check_truth_covers(const TrajectoryTruth& truth, double imu_end_s, const std::string& file) {
  if (truth.t_s.size() < 2) throw InputError(file, 0, "ground truth has fewer than 2 samples");
  const double period = (truth.t_s.back() - truth.t_s.front()) / static_cast<double>(truth.t_s.size() - 1);
  if (truth.t_s.back() + 2.0 * period < imu_end_s) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "ground truth ends at %.3f s, before the IMU series (%.3f s): it must cover every IMU sample",
                  truth.t_s.back(), imu_end_s);
    throw InputError(file, 0, buf);
  }
}

double horizontal_path_length(const std::vector<engine::Vec3>& p) {
  double d = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) d += std::hypot(p[k].x() - p[k - 1].x(), p[k].y() - p[k - 1].y());
  return d;
}

}  // namespace pdr::datasets
