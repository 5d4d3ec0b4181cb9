#pragma once
// MPU-6050 full-scale ranges and the counts-to-SI conversion (docs/methods/mpu6050.md s2).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace pdr::engine {

/// g used by the reference implementation to turn counts into m/s^2 (exactly 9.81).
inline constexpr double kReferenceGravity = 9.81;  // m/s^2
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;  ///< one degree in radians
inline constexpr double kDegPerRad = 180.0 / kPi;

inline constexpr std::array<double, 4> kAccelLsbPerG{16384.0, 8192.0, 4096.0, 2048.0};
inline constexpr std::array<double, 4> kGyroLsbPerDps{131.0, 65.5, 32.8, 16.4};
inline constexpr std::array<double, 4> kAccelFullScaleG{2.0, 4.0, 8.0, 16.0};
inline constexpr std::array<double, 4> kGyroFullScaleDps{250.0, 500.0, 1000.0, 2000.0};

inline constexpr int kCountMin = -32768;
inline constexpr int kCountMax = 32767;

/// A range configuration C<a><g>: accelerometer and gyroscope range indices 0..3.
struct RangeConfig {
  int accel = 3;
  int gyro = 3;
  friend bool operator==(const RangeConfig&, const RangeConfig&) = default;
};

/// "C03" -> {0, 3}; nullopt when the code is not C followed by two digits 0..3.
std::optional<RangeConfig> parse_config_code(std::string_view code);
std::string config_code(RangeConfig c);

/// counts / LSB_per_g * 9.81 (reference semantics: division first, then g).
inline double accel_counts_to_mps2(double counts, int range) {
  return counts / kAccelLsbPerG[static_cast<std::size_t>(range)] * kReferenceGravity;
}
/// counts / LSB_per_dps * (pi / 180), as numpy's deg2rad.
inline double gyro_counts_to_radps(double counts, int range) {
  return counts / kGyroLsbPerDps[static_cast<std::size_t>(range)] * (kPi / 180.0);
}
/// A saturated reading is exactly one of the int16 limits.
inline bool is_saturated(int counts) { return counts == kCountMin || counts == kCountMax; }

}  // namespace pdr::engine
