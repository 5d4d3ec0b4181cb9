#include "engine/stance/paper_detector.hpp"

#include <algorithm>
#include <cmath>

namespace pdr::engine {

namespace {
// numpy evaluates sqrt(x**2 + y**2 + z**2) left to right.
double norm_lr(const Vec3& v) { return std::sqrt((v.x() * v.x() + v.y() * v.y()) + v.z() * v.z()); }
}  // namespace

std::vector<std::uint8_t> raw_stance(const ImuSeries& imu, const StanceDetectorSettings& s) {
  std::vector<std::uint8_t> out(imu.size());
  std::transform(imu.begin(), imu.end(), out.begin(), [&](const ImuSample& m) {
    const double f = round4(norm_lr(m.b_f));
    const double w = round4(norm_lr(m.b_omega));
    return static_cast<std::uint8_t>(w < s.gyro_threshold && f > s.accel_low && f < s.accel_high);
  });
  return out;
}

void window_filter(std::vector<std::uint8_t>& s, int window) {
  const auto w = static_cast<std::size_t>(std::max(window, 1));
  if (s.size() < w) return;
  const std::size_t last = s.size() - w;
  for (std::size_t k = 0; k <= last; ++k)
    if (s[k] && s[k + w - 1]) std::fill_n(s.begin() + static_cast<std::ptrdiff_t>(k), w, 1);
  for (std::size_t k = 0; k <= last; ++k)
    if (!s[k] && !s[k + w - 1]) std::fill_n(s.begin() + static_cast<std::ptrdiff_t>(k), w, 0);
}

std::vector<std::uint8_t> detect_stance(const ImuSeries& imu, const StanceDetectorSettings& s) {
  auto out = raw_stance(imu, s);
  window_filter(out, s.window);
  return out;
}

}  // namespace pdr::engine
