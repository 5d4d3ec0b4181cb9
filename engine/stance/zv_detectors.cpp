#include "engine/stance/zv_detectors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pdr::engine {

namespace {

double sq(const Vec3& v) { return v.x() * v.x() + v.y() * v.y() + v.z() * v.z(); }

/// docs/methods/pyshoe.md s5 block windowing: every sample of block b gets S_b / W, the tail stays 0.
template <class BlockSum>
std::vector<double> block_statistic(std::size_t n, int window, BlockSum&& block_sum) {
  std::vector<double> T(n, 0.0);
  const auto w = static_cast<std::size_t>(std::max(window, 1));
  for (std::size_t b = 0; b + w <= n; b += w)
    std::fill_n(T.begin() + static_cast<std::ptrdiff_t>(b), w, block_sum(b, w) / static_cast<double>(w));
  return T;
}

Vec3 accel_mean(const ImuSeries& imu, std::size_t b, std::size_t w) {
  Vec3 m = Vec3::Zero();
  for (std::size_t s = b; s < b + w; ++s) m += imu[s].b_f;
  return m / static_cast<double>(w);
}

}  // namespace

std::vector<double> shoe_statistic(const ImuSeries& imu, int window, double var_a, double var_w, double gravity) {
  return block_statistic(imu.size(), window, [&](std::size_t b, std::size_t w) {
    const Vec3 m = accel_mean(imu, b, w);
    const Vec3 g_dir = gravity * m / m.norm();
    double S = 0.0;
    for (std::size_t s = b; s < b + w; ++s) {  // accelerometer term, then gyro term (as PyShoe)
      S += sq(imu[s].b_f - g_dir) / var_a;
      S += sq(imu[s].b_omega) / var_w;
    }
    return S;
  });
}

std::vector<double> ared_statistic(const ImuSeries& imu, int window) {
  return block_statistic(imu.size(), window, [&](std::size_t b, std::size_t w) {
    double S = 0.0;
    for (std::size_t s = b; s < b + w; ++s) S += sq(imu[s].b_omega);
    return S;
  });
}

std::vector<double> amvd_statistic(const ImuSeries& imu, int window) {
  return block_statistic(imu.size(), window, [&](std::size_t b, std::size_t w) {
    const Vec3 m = accel_mean(imu, b, w);
    double S = 0.0;
    for (std::size_t s = b; s < b + w; ++s) S += sq(imu[s].b_f - m);
    return S;
  });
}

std::vector<double> mbgtd_statistic(const ImuSeries& imu, int window) {
  const std::size_t n = imu.size();
  std::vector<double> T(n, 1.0);  // the last W-1 samples: T = 1 (keep)
  const auto W = static_cast<std::size_t>(std::max(window, 2));
  if (n < W) return T;
  // dist[k * (W-1) + (d-1)] = |a_k - a_{k+d}|, d = 1 .. W-1: each pair once.
  std::vector<double> dist((n - 1) * (W - 1), 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k)
    for (std::size_t d = 1; d < W && k + d < n; ++d) dist[k * (W - 1) + d - 1] = (imu[k].b_f - imu[k + d].b_f).norm();
  std::vector<double> suffix(W * (W + 1));  // suffix[i*(W+1)+t] = sum_{j>=t} |a_i - a_j| (j > i)
  for (std::size_t k = 0; k + W <= n; ++k) {
    for (std::size_t i = 0; i + 1 < W; ++i) {
      double acc = 0.0;
      suffix[i * (W + 1) + W] = 0.0;
      for (std::size_t j = W - 1; j > i; --j) {
        acc += dist[(k + i) * (W - 1) + (j - i) - 1];
        suffix[i * (W + 1) + j] = acc;
      }
    }
    // D(s, t) = sum_{i<=s} suffix_i(t) / ((t - s)(W - t + 1)), s < t (docs/methods/pyshoe.md s5, keep the
    // normaliser); the sum over i grows with s, so each t walks s upwards once.
    double best = -1.0;
    for (std::size_t t = 1; t < W; ++t) {
      double sum = 0.0;
      for (std::size_t s = 0; s < t; ++s) {
        sum += suffix[s * (W + 1) + t];
        best = std::max(best, sum / (static_cast<double>(t - s) * static_cast<double>(W - t + 1)));
      }
    }
    T[k] = best;
  }
  return T;
}

std::vector<double> vicon_statistic(const std::vector<Vec3>& pos, const ImuSeries& imu, int window) {
  const std::size_t N = pos.size();
  const auto w = static_cast<std::size_t>(std::max(window, 1));
  std::vector<double> T(N, 0.0);
  const std::size_t pad = (w - 1) / 2 + 1;
  if (N < w + 2 || N != imu.size()) return T;
  std::vector<Vec3> smooth(N);
  for (int c = 0; c < 3; ++c) {
    std::vector<double> C(N), v(N);
    double acc = 0.0;
    for (std::size_t j = 0; j < N; ++j) C[j] = acc += pos[j][c];  // sequential cumulative sum
    for (std::size_t j = 0; j < N; ++j) v[j] = j >= w ? C[j] - C[j - w] : C[j];
    // v[w-1 .. N-3] / w (N-w-1 values), edge-padded by `pad` on both sides (docs/methods/pyshoe.md s5)
    const std::size_t count = N - w - 1;
    for (std::size_t i = 0; i < count; ++i) smooth[pad + i][c] = v[w - 1 + i] / static_cast<double>(w);
    for (std::size_t i = 0; i < pad; ++i) {
      smooth[i][c] = smooth[pad][c];
      smooth[pad + count + i][c] = smooth[pad + count - 1][c];
    }
  }
  for (std::size_t i = 0; i + 1 < N; ++i) {
    const double dt = imu[i + 1].t_s - imu[i].t_s;
    T[i] = ((smooth[i + 1] - smooth[i]) / dt).norm();
  }
  T[N - 1] = T[N - 2];
  return T;
}

AdaptiveSplit adaptive_split(const std::vector<double>& statistic, double offset_dec) {
  AdaptiveSplit out;
  std::vector<double> L;
  L.reserve(statistic.size());
  for (const double T : statistic)
    if (T > 0.0 && std::isfinite(T)) L.push_back(std::log10(T));
  std::sort(L.begin(), L.end());
  if (L.size() < 2 || L.front() == L.back()) return out;
  // Otsu (1979): the split k maximising w0 w1 (m0 - m1)^2 over the sorted values; prefix sums
  // make every candidate O(1). Splits only between distinct values.
  const auto n = static_cast<double>(L.size());
  double total = 0.0;
  for (const double x : L) total += x;
  double below = 0.0, best = -1.0;
  std::size_t best_k = 0;
  for (std::size_t k = 1; k < L.size(); ++k) {
    below += L[k - 1];
    if (L[k] == L[k - 1]) continue;
    const double n0 = static_cast<double>(k), n1 = n - n0;
    const double m0 = below / n0, m1 = (total - below) / n1;
    const double between = n0 * n1 * (m0 - m1) * (m0 - m1);
    if (between > best) {
      best = between;
      best_k = k;
      out.separation_dec = m1 - m0;
    }
  }
  out.two_classes = true;
  const double split = 0.5 * (L[best_k - 1] + L[best_k]) + offset_dec;
  out.threshold = std::pow(10.0, split);
  std::size_t stance = 0;
  for (const double T : statistic) stance += T < out.threshold;
  out.stance_fraction = static_cast<double>(stance) / static_cast<double>(statistic.size());
  return out;
}

StrideThreshold stride_threshold(const std::vector<double>& statistic, double dt, double quantile, double offset_dec,
                                 double min_period_s, double max_period_s) {
  StrideThreshold out;
  const std::size_t n = statistic.size();
  double floor = std::numeric_limits<double>::infinity();
  for (const double T : statistic)
    if (T > 0.0 && std::isfinite(T)) floor = std::min(floor, T);
  if (!std::isfinite(floor) || !(dt > 0.0)) return out;
  std::vector<double> L(n);
  double mean = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double T = statistic[k];
    L[k] = std::log10(T > 0.0 && std::isfinite(T) ? T : floor);
    mean += L[k] / static_cast<double>(n);
  }
  // Stride period: the autocorrelation's largest value over the plausible lags (cadence).
  const auto lo = static_cast<std::size_t>(std::max(1.0, std::round(min_period_s / dt)));
  const auto hi = std::min(static_cast<std::size_t>(std::round(max_period_s / dt)), n / 2);
  std::size_t period = n;  // too short for two strides: one window, the whole recording
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t lag = lo; lag <= hi; ++lag) {
    double c = 0.0;
    for (std::size_t k = 0; k + lag < n; ++k) c += (L[k] - mean) * (L[k + lag] - mean);
    c /= static_cast<double>(n - lag);
    if (c > best) {
      best = c;
      period = lag;
    }
  }
  std::vector<double> minima;
  const std::size_t step = std::max<std::size_t>(period / 2, 1);
  for (std::size_t b = 0; b + period <= n; b += step)
    minima.push_back(*std::min_element(L.begin() + static_cast<std::ptrdiff_t>(b),
                                       L.begin() + static_cast<std::ptrdiff_t>(b + period)));
  if (minima.empty()) minima.push_back(*std::min_element(L.begin(), L.end()));
  std::sort(minima.begin(), minima.end());
  // linear interpolation between order statistics (numpy.percentile's default)
  const double q = std::clamp(quantile, 0.0, 1.0) * static_cast<double>(minima.size() - 1);
  const auto i = static_cast<std::size_t>(q);
  const double level =
      i + 1 < minima.size() ? minima[i] + (q - static_cast<double>(i)) * (minima[i + 1] - minima[i]) : minima[i];
  out.threshold = std::pow(10.0, level + offset_dec);
  out.period_s = static_cast<double>(period) * dt;
  out.windows = minima.size();
  return out;
}

std::vector<std::uint8_t> labels_below(const std::vector<double>& statistic, double threshold) {
  std::vector<std::uint8_t> out(statistic.size());
  std::transform(statistic.begin(), statistic.end(), out.begin(),
                 [&](double T) { return static_cast<std::uint8_t>(T < threshold); });
  return out;
}

}  // namespace pdr::engine
