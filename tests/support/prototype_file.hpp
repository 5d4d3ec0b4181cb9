#pragma once
// Text of small prototype files (shared/datasets/iez/README.md layout, LF line ends, one row per
// line so that row k is line k + 1) for the bad-input tests, with both IMUs equal.
#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace pdr::test {

/// ax ay az gx gy gz in raw counts of one IMU.
using Counts6 = std::array<std::int32_t, 6>;

/// At rest, level, in C00 (+-2 g: 16384 counts = 1 g = 9.81 m/s^2 exactly).
inline constexpr Counts6 kRestC00{0, 0, 16384, 0, 0, 0};
/// Level but turning at 100 deg/s about z (C00: 131 counts per deg/s): never at rest.
inline constexpr Counts6 kSpinningC00{0, 0, 16384, 0, 0, 13100};
/// No specific force at all (free fall / a dead accelerometer): the alignment's roll is 0/0.
inline constexpr Counts6 kNoForce{0, 0, 0, 0, 0, 0};

/// `n` rows 10 ms apart; `row(k)` gives the counts of sample k, `t_ms(k)` may override the time.
inline std::string prototype_text(std::size_t n, const std::function<Counts6(std::size_t)>& row,
                                  const std::function<std::int64_t(std::size_t)>& t_ms = {}) {
  std::string s;
  for (std::size_t k = 0; k < n; ++k) {
    s += std::to_string(t_ms ? t_ms(k) : static_cast<std::int64_t>(10 * k));
    const Counts6 c = row(k);
    for (int imu = 0; imu < 2; ++imu)
      for (auto v : c) s += "," + std::to_string(v);
    s += "\n";
  }
  return s;
}

inline std::string prototype_text(std::size_t n, const Counts6& every_row) {
  return prototype_text(n, [&](std::size_t) { return every_row; });
}

}  // namespace pdr::test
