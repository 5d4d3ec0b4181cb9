#include "engine/zv_detectors.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace pdr::engine {

namespace {

double sq(const Vec3& v) { return v.x() * v.x() + v.y() * v.y() + v.z() * v.z(); }

/// docs/methods/pyshoe.md s5 block windowing: every sample of block b gets S_b / W, the tail stays 0.
template <class BlockSum>
std::vector<double> block_statistic(std::size_t n, int window, BlockSum&& block_sum) {
  std::vector<double> T(n, 0.0);
  const auto w = static_cast<std::size_t>(std::max(window, 1));
  for (std::size_t b = 0; b + w <= n; b += w) std::fill_n(T.begin() + static_cast<std::ptrdiff_t>(b), w, block_sum(b, w) / static_cast<double>(w));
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

std::vector<std::uint8_t> labels_below(const std::vector<double>& statistic, double threshold) {
  std::vector<std::uint8_t> out(statistic.size());
  std::transform(statistic.begin(), statistic.end(), out.begin(), [&](double T) { return static_cast<std::uint8_t>(T < threshold); });
  return out;
}

}  // namespace pdr::engine
