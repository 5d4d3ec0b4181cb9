#pragma once
// The prototype's CSV (shared/datasets/iez/README.md): no header, 13 columns
// t_ms, ax1..gz1, ax2..gz2 as raw int16 counts; blank lines and CRLF tolerated. The loader
// reads it through csv_format.hpp's iez_format(imu); the rows of counts here serve work on the
// counts themselves (range emulation, writing simulated walks), and tests check both agree.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/recording.hpp"

namespace pdr::datasets {

struct IezRow {
  std::int64_t t_ms = 0;
  std::array<std::int32_t, 12> counts{};  ///< ax1 ay1 az1 gx1 gy1 gz1 ax2 ay2 az2 gx2 gy2 gz2
  std::size_t line = 0;                   ///< 1-based line in the file
};

/// Parses the text of a prototype file; `name` is used in error messages.
std::vector<IezRow> parse_iez_csv(std::string_view text, const std::string& name);
std::vector<IezRow> read_iez_csv(const std::string& path);

/// Configuration of IMU 1 or 2 from a file name "conf-<a1><g1><a2><g2>-...".
std::optional<engine::RangeConfig> config_from_filename(const std::string& path, int imu);

/// Counts of one IMU to SI (docs/methods/mpu6050.md s2), with clipping counted.
Recording to_recording(const std::vector<IezRow>& rows, int imu, engine::RangeConfig config, const std::string& path);

/// Writes rows in the prototype's format (CRLF, a blank line after each row).
std::string format_iez_csv(const std::vector<IezRow>& rows);

}  // namespace pdr::datasets
