#include "datasets/formats/truth_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"

namespace pdr::datasets {

namespace {
std::string replaced(std::string s, const std::string& key, const std::string& value) {
  for (auto at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size()))
    s.replace(at, key.size(), value);
  return s;
}

std::string label(const Column& c) {
  return c.name.empty() ? "column " + std::to_string(c.number) : "column '" + c.name + "'";
}
}  // namespace

std::string truth_file_path(const TruthFileSpec& spec, const std::string& recording_path, int imu) {
  const std::filesystem::path rec(recording_path);
  const auto name = replaced(replaced(spec.pattern, "{name}", rec.stem().string()), "{imu}", std::to_string(imu));
  return (rec.parent_path() / name).string();
}

GroundTruth read_truth_file(const std::string& path, const TruthFileSpec& spec, std::size_t imu_samples) {
  const std::string text = read_text_file(path);
  const bool footsteps = spec.kind == TruthFileKind::kFootsteps;
  // The columns read, in order: [time | stride], x, y, z (z may be absent for footsteps).
  std::vector<Column> wanted;
  if (footsteps)
    wanted.push_back(spec.stride);
  else if (spec.time)
    wanted.push_back(*spec.time);
  for (const auto& c : spec.position) wanted.push_back(c);
  const bool has_z = !(footsteps && spec.position[2].name.empty() && spec.position[2].number == 0);
  if (!has_z) wanted.pop_back();
  std::vector<std::size_t> field(wanted.size());
  const auto resolve = [&](const std::vector<std::string_view>* header, std::size_t line) {
    for (std::size_t i = 0; i < wanted.size(); ++i) {
      const auto& c = wanted[i];
      if (c.name.empty()) {
        field[i] = c.number - 1;
        continue;
      }
      const auto it = std::find(header->begin(), header->end(), c.name);
      if (it == header->end()) throw InputError(path, line, "header lacks " + label(c) + " (truth file)");
      field[i] = static_cast<std::size_t>(it - header->begin());
    }
  };
  if (!spec.header) resolve(nullptr, 0);
  bool have_header = !spec.header;
  std::size_t skipped = 0;
  std::vector<double> t_s;
  std::vector<int> strides;
  std::vector<engine::Vec3> pos_m;
  for_each_line(text, [&](std::size_t line, std::string_view s) {
    if (skipped < spec.skip_lines) {
      ++skipped;
      return;
    }
    const auto fields = split_fields(s, spec.delimiter);
    if (!have_header) {
      resolve(&fields, line);
      have_header = true;
      return;
    }
    const auto number = [&](std::size_t i) {
      if (field[i] >= fields.size())
        throw InputError(path, line,
                         "row has " + std::to_string(fields.size()) + " fields, " + label(wanted[i]) + " is missing");
      return parse_double(fields[field[i]], path, line, label(wanted[i]));
    };
    std::size_t i = 0;
    if (footsteps) {
      const double n = number(i++);
      if (n != std::floor(n))
        throw InputError(path, line, "a stride number must be whole, got " + std::string(fields[field[0]]));
      if (!strides.empty() && static_cast<int>(n) != strides.back() + 1)
        throw InputError(path, line,
                         "strides must be consecutive: " + std::to_string(static_cast<int>(n)) + " after " +
                             std::to_string(strides.back()));
      strides.push_back(static_cast<int>(n));
    } else if (spec.time) {
      const double t = number(i++) * spec.time_scale_s + spec.time_offset_s;
      if (!t_s.empty() && !(t > t_s.back()))
        throw InputError(
            path, line,
            "truth times must increase: " + std::to_string(t) + " s after " + std::to_string(t_s.back()) + " s");
      t_s.push_back(t);
    }
    engine::Vec3 p = engine::Vec3::Zero();
    for (int axis = 0; axis < (has_z ? 3 : 2); ++axis)
      p[axis] = number(i++) * spec.position_scale_m * spec.position[static_cast<std::size_t>(axis)].sign;
    pos_m.push_back(p);
  });
  if (pos_m.size() < 2)
    throw InputError(path, 0, "a truth file needs at least 2 rows of data, it has " + std::to_string(pos_m.size()));
  if (footsteps) return FootstepTruth{std::move(strides), std::move(pos_m), spec.frame};
  TrajectoryTruth t;
  t.per_imu_sample = !spec.time;
  if (t.per_imu_sample && pos_m.size() != imu_samples)
    throw InputError(path, 0,
                     "a trajectory without a time column has one row per IMU sample: " + std::to_string(pos_m.size()) +
                         " rows for " + std::to_string(imu_samples) + " samples");
  t.t_s = std::move(t_s);
  t.pos_m = std::move(pos_m);
  t.z_up = spec.z_up;
  t.left_handed = spec.left_handed;
  t.frame = spec.frame;
  return t;
}

}  // namespace pdr::datasets
