#pragma once
// The x-io walks for the XIO tests: parsed as x-io's script does (docs/methods/xio-gait-tracking.md s2:
// every row, strtod, then float), independent of pdrbench's loader; and the reference outputs.
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/filters/xio_gait_tracking.hpp"
#include "support/shared_data.hpp"

namespace pdr::test {

inline std::string xio_walk_path(const std::string& walk) { return shared_file("datasets/xio/" + walk + "_walk.csv"); }

/// Rows as parsed doubles: t, gyro x/y/z [deg/s], accel x/y/z [g].
inline std::vector<std::array<double, 7>> read_xio_rows(const std::string& walk) {
  std::ifstream in(xio_walk_path(walk));
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::array<double, 7>> rows;
  while (std::getline(in, line)) {
    std::array<double, 7> r{};
    const char* p = line.c_str();
    for (auto& v : r) {
      char* end = nullptr;
      v = std::strtod(p, &end);
      p = *end == ',' ? end + 1 : end;
    }
    rows.push_back(r);
  }
  return rows;
}

inline engine::XioInput read_xio_input(const std::string& walk) {
  engine::XioInput in;
  for (const auto& r : read_xio_rows(walk)) {
    in.t_s.push_back(r[0]);
    in.gyro_dps.push_back({static_cast<float>(r[1]), static_cast<float>(r[2]), static_cast<float>(r[3])});
    in.accel_g.push_back({static_cast<float>(r[4]), static_cast<float>(r[5]), static_cast<float>(r[6])});
  }
  return in;
}

/// s3: dt[0] = 0, dt[i] = t[i] - t[i-1].
inline std::vector<double> xio_steps(const engine::XioInput& in) {
  std::vector<double> dt(in.t_s.size(), 0.0);
  for (std::size_t i = 1; i < dt.size(); ++i) dt[i] = in.t_s[i] - in.t_s[i - 1];
  return dt;
}

inline nlohmann::json xio_reference() {
  std::ifstream in(shared_file("spec/reference_xio.json"));
  return nlohmann::json::parse(in);
}

}  // namespace pdr::test
