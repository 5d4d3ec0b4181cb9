#include "datasets/formats/iez_csv.hpp"

#include <filesystem>
#include <sstream>

#include "datasets/formats/csv_format.hpp"
#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"

namespace pdr::datasets {

namespace {
constexpr std::array<const char*, 13> kColumns{"t_ms", "ax1", "ay1", "az1", "gx1", "gy1", "gz1",
                                               "ax2",  "ay2", "az2", "gx2", "gy2", "gz2"};
}

std::vector<IezRow> parse_iez_csv(std::string_view text, const std::string& name) {
  std::vector<IezRow> rows;
  rows.reserve(text.size() / 60);
  for_each_line(text, [&](std::size_t line, std::string_view s) {
    const auto fields = split_fields(s, ',');
    if (fields.size() != kColumns.size())
      throw InputError(name, line, "expected 13 columns (t_ms and 12 counts), found " + std::to_string(fields.size()));
    IezRow row;
    row.line = line;
    row.t_ms = parse_int(fields[0], name, line, kColumns[0]);
    for (std::size_t i = 0; i < 12; ++i) {
      const std::int64_t c = parse_int(fields[i + 1], name, line, kColumns[i + 1]);
      if (c < engine::kCountMin || c > engine::kCountMax)
        throw InputError(
            name, line,
            std::string(kColumns[i + 1]) + " = " + std::to_string(c) + " is outside the int16 range of a raw count");
      row.counts[i] = static_cast<std::int32_t>(c);
    }
    rows.push_back(row);
  });
  if (rows.empty()) throw InputError(name, 0, "no data rows");
  return rows;
}

std::vector<IezRow> read_iez_csv(const std::string& path) { return parse_iez_csv(read_text_file(path), path); }

std::optional<engine::RangeConfig> config_from_filename(const std::string& path, int imu) {
  const std::string stem = std::filesystem::path(path).filename().string();
  if (stem.size() < 9 || stem.rfind("conf-", 0) != 0) return std::nullopt;
  const std::string code = stem.substr(5, 4);
  for (char c : code)
    if (c < '0' || c > '3') return std::nullopt;
  const std::size_t off = imu == 2 ? 2 : 0;
  return engine::RangeConfig{code[off] - '0', code[off + 1] - '0'};
}

Recording to_recording(const std::vector<IezRow>& rows, int imu, engine::RangeConfig config, const std::string& path) {
  Recording r;
  r.source = path;
  r.id = recording_id(path, imu, SensorNaming::kImuNumber);
  r.imu = imu;
  r.config = config;
  r.facts = recording_facts(iez_format(imu));  // the prototype's nominal 100 Hz, as its format states
  r.samples.resize(rows.size());
  const std::size_t off = imu == 2 ? 6 : 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& c = rows[k].counts;
    auto& s = r.samples[k];
    s.t_s = static_cast<double>(rows[k].t_ms) * 1e-3;
    bool accel_clipped = false, gyro_clipped = false;
    for (int i = 0; i < 3; ++i) {
      const auto ia = off + static_cast<std::size_t>(i);
      const auto ig = ia + 3;
      s.b_f[i] = engine::accel_counts_to_mps2(c[ia], config.accel);
      s.b_omega[i] = engine::gyro_counts_to_radps(c[ig], config.gyro);
      if (engine::is_saturated(c[ia])) {
        ++r.clipped.accel_axis[static_cast<std::size_t>(i)];
        accel_clipped = true;
      }
      if (engine::is_saturated(c[ig])) {
        ++r.clipped.gyro_axis[static_cast<std::size_t>(i)];
        gyro_clipped = true;
      }
    }
    r.clipped.accel_samples += accel_clipped;
    r.clipped.gyro_samples += gyro_clipped;
  }
  return r;
}

std::string format_iez_csv(const std::vector<IezRow>& rows) {
  std::ostringstream out;
  for (const auto& r : rows) {
    out << r.t_ms;
    for (auto c : r.counts) out << ',' << c;
    out << "\r\n\r\n";
  }
  return std::move(out).str();
}

}  // namespace pdr::datasets
