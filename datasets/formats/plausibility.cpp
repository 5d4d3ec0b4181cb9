#include "datasets/formats/plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pdr::datasets {

namespace {

std::string figure(double x) {
  char s[32];
  std::snprintf(s, sizeof s, x >= 100.0 ? "%.0f" : x >= 1.0 ? "%.2f" : "%.3g", x);
  return s;
}

// The likely cause of a rest reading r far from g: the unit conversions that produce it.
std::string rest_cause(double r, double g) {
  if (r > 0.08 * g && r < 0.12 * g) return "g given as m/s^2?";  // 1 g read as 1 m/s^2
  if (r > 0.8 * g * g && r < 1.2 * g * g) return "m/s^2 given as g (scaled by g twice)?";
  if (r > 500.0) return "raw counts given as m/s^2 (e.g. 16384 per g)?";
  return "a wrong accelerometer unit or scale?";
}

}  // namespace

Plausibility assess_plausibility(const engine::ImuSeries& samples, const PlausibilitySettings& s) {
  Plausibility p;
  const std::size_t n = samples.size();
  if (n < 2) return p;
  std::vector<double> f(n);
  for (std::size_t k = 0; k < n; ++k) {
    f[k] = samples[k].b_f.norm();
    p.max_accel_mps2 = std::max(p.max_accel_mps2, f[k]);
    p.peak_gyro_radps = std::max(p.peak_gyro_radps, samples[k].b_omega.norm());
  }
  if (!(p.max_accel_mps2 >= s.no_gravity_mps2)) {
    p.error = "no gravity in the accelerometer: |f| is at most " + figure(p.max_accel_mps2) +
              " m/s^2 in every sample (at rest an accelerometer reads about " + figure(s.g) +
              "): an empty accelerometer column, or a file of zeros?";
    return p;
  }
  // The stillest window: least variance of |f| over `w` samples (prefix sums), its mean the rest reading.
  const double span = samples.back().t_s - samples.front().t_s;
  const double dt = span > 0.0 ? span / static_cast<double>(n - 1) : 0.01;
  const auto w = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(s.rest_window_s / dt)), 2, n);
  std::vector<double> sum(n + 1, 0.0), sq(n + 1, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    sum[k + 1] = sum[k] + f[k];
    sq[k + 1] = sq[k] + f[k] * f[k];
  }
  double best = INFINITY;
  const auto wd = static_cast<double>(w);
  for (std::size_t k = 0; k + w <= n; ++k) {
    const double mean = (sum[k + w] - sum[k]) / wd;
    const double var = (sq[k + w] - sq[k]) / wd - mean * mean;
    if (var < best) {
      best = var;
      p.rest_accel_mps2 = mean;
    }
  }
  const double r = p.rest_accel_mps2;
  if (std::abs(r - s.g) > s.rest_tolerance * s.g)
    p.warnings.push_back("the accelerometer reads " + figure(r) + " m/s^2 at rest (its stillest " +
                         figure(s.rest_window_s) + " s), far from 1 g (" + figure(s.g) +
                         " m/s^2): " + rest_cause(r, s.g));
  if (p.peak_gyro_radps > s.gyro_peak_max_radps)
    p.warnings.push_back("gyro peaks " + figure(p.peak_gyro_radps) +
                         " rad/s, beyond any MEMS gyroscope's range (about 35 rad/s): deg/s given as rad/s?");
  const bool moves = p.max_accel_mps2 > r + s.moving_accel_mps2;
  if (moves && p.peak_gyro_radps < s.gyro_peak_min_radps)
    p.warnings.push_back(
        "gyro peaks " + figure(p.peak_gyro_radps) + " rad/s while the foot moves (|f| up to " +
        figure(p.max_accel_mps2) +
        " m/s^2; a walking foot turns at several rad/s): rad/s converted twice, or a gyro in rad/s read as deg/s?");
  return p;
}

}  // namespace pdr::datasets
