#include "engine/stance/gaitmap_detector.hpp"

#include <cmath>

namespace pdr::engine {

namespace {

/// Python's round(): to the nearest integer, ties to even.
int round_half_even(double x) {
  const double r = std::nearbyint(x);  // the default rounding mode is to nearest, ties to even
  return static_cast<int>(r);
}

/// |v|^2 as gaitmap computes it: the norm rounded, then squared.
double rounded_norm_squared(const Vec3& v) {
  const double n = std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z());
  return n * n;
}

}  // namespace

GaitmapWindow gaitmap_window(const GaitmapZuptSettings& s, double dt) {
  GaitmapWindow w;
  const double fs = 1.0 / dt;
  w.length = round_half_even(fs * s.window_s);
  w.overlap = round_half_even(static_cast<double>(w.length) * s.overlap);
  return w;
}

GaitmapZupts detect_gaitmap_zupts(const ImuSeries& imu, const GaitmapZuptSettings& s, double threshold, double dt) {
  GaitmapZupts out;
  const GaitmapWindow w = gaitmap_window(s, dt);
  if (!(s.overlap >= 0.0 && s.overlap < 1.0) || w.length < 3 || w.overlap >= w.length) {
    out.failure =
        "gaitmap detector: the window must hold at least 3 samples and the overlap be below the window (got " +
        std::to_string(w.length) + " samples, overlap " + std::to_string(w.overlap) + ")";
    return out;
  }
  const std::size_t n = imu.size();
  out.zupt.assign(n, 0);
  const auto L = static_cast<std::size_t>(w.length);
  if (n < L) return out;  // no full window: no ZUPT at all, as gaitmap
  // Gravity direction from the mean of the whole recording (not per window as Skog's SHOE).
  Vec3 sum = Vec3::Zero();
  for (const auto& m : imu) sum += m.b_f;
  const Vec3 mean = sum / static_cast<double>(n);
  const Vec3 g_dir = mean / std::sqrt(mean.x() * mean.x() + mean.y() * mean.y() + mean.z() * mean.z());
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i)
    c[i] = rounded_norm_squared(imu[i].b_f - s.gravity * g_dir) / s.acc_variance +
           rounded_norm_squared(imu[i].b_omega) / s.gyr_variance;
  // Full windows only, from sample 0 every L - O samples; static if the mean is <= G.
  const std::size_t step = L - static_cast<std::size_t>(w.overlap);
  for (std::size_t start = 0; start + L <= n; start += step) {
    double window_sum = 0.0;
    for (std::size_t k = start; k < start + L; ++k) window_sum += c[k];
    if (window_sum / static_cast<double>(L) <= threshold)
      for (std::size_t k = start; k < start + L; ++k) out.zupt[k] = 1;
  }
  return out;
}

}  // namespace pdr::engine
