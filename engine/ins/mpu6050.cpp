#include "engine/ins/mpu6050.hpp"

namespace pdr::engine {

std::optional<RangeConfig> parse_config_code(std::string_view code) {
  if (code.size() != 3 || (code[0] != 'C' && code[0] != 'c')) return std::nullopt;
  const int a = code[1] - '0';
  const int g = code[2] - '0';
  if (a < 0 || a > 3 || g < 0 || g > 3) return std::nullopt;
  return RangeConfig{a, g};
}

std::string config_code(RangeConfig c) {
  return std::string{'C', static_cast<char>('0' + c.accel), static_cast<char>('0' + c.gyro)};
}

}  // namespace pdr::engine
