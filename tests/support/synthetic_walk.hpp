#pragma once
// Small synthetic fixtures for engine tests: a foot at rest and a straight walk whose signals
// are derived exactly from a known pose (level heading, pitch about y during the swing).
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace pdr::test {

using engine::ImuSample;
using engine::ImuSeries;
using engine::Mat3;
using engine::Vec3;

inline constexpr double kG = 9.81;
inline constexpr double kTwoPi = 6.283185307179586;

/// Deterministic standard-normal-ish noise (sum of uniforms from an LCG), same on every machine.
class TestNoise {
 public:
  explicit TestNoise(std::uint64_t seed) : state_(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double normal() {
    double s = 0.0;
    for (int i = 0; i < 12; ++i) s += uniform();
    return s - 6.0;
  }

 private:
  double uniform() {
    state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state_ >> 11) * (1.0 / 9007199254740992.0);
  }
  std::uint64_t state_;
};

struct WalkSpec {
  double rate_hz = 100.0;
  double rest_s = 3.0;  ///< standing before the first stride
  int strides = 8;
  double stride_m = 1.2;
  double stance_s = 0.5;
  double swing_s = 0.8;
  double swing_pitch = 0.6;   ///< peak foot pitch in the swing [rad]
  double swing_height = 0.1;  ///< peak foot lift [m]
  double end_rest_s = 1.5;
  Vec3 b_gyro_bias = Vec3::Zero();
  Vec3 b_accel_bias = Vec3::Zero();
  double noise_accel = 0.0;  ///< white noise sd [m/s^2]
  double noise_gyro = 0.0;   ///< white noise sd [rad/s]
  std::uint64_t seed = 1;
};

inline Mat3 rot_y(double a) {
  Mat3 R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}

/// Walk along +x. Swing of duration T over tau = t/T: x = L (tau - sin(2 pi tau)/(2 pi)),
/// z = h (1 - cos 2 pi tau)/2, pitch = P (1 - cos 2 pi tau)/2; all derivatives vanish at both
/// ends, so the foot is exactly at rest in stance. f^b = R^T (a^n + g), w^b = [0, pitch', 0].
inline ImuSeries make_straight_walk(const WalkSpec& s) {
  ImuSeries out;
  TestNoise noise(s.seed);
  const double dt = 1.0 / s.rate_hz;
  const double stride_s = s.stance_s + s.swing_s;
  const double total = s.rest_s + s.strides * stride_s + s.end_rest_s;
  const auto n = static_cast<std::size_t>(total * s.rate_hz);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    Vec3 a_n = Vec3::Zero();
    double pitch = 0.0, pitch_rate = 0.0;
    const double tw = t - s.rest_s;
    if (tw >= 0.0 && tw < s.strides * stride_s) {
      const double in_stride = std::fmod(tw, stride_s) - s.stance_s;
      if (in_stride > 0.0) {
        const double T = s.swing_s, tau = in_stride / T, w = kTwoPi / T;
        a_n.x() = s.stride_m / (T * T) * kTwoPi * std::sin(kTwoPi * tau);
        a_n.z() = s.swing_height / 2.0 * w * w * std::cos(kTwoPi * tau);
        pitch = s.swing_pitch * (1.0 - std::cos(kTwoPi * tau)) / 2.0;
        pitch_rate = s.swing_pitch / 2.0 * w * std::sin(kTwoPi * tau);
      }
    }
    ImuSample m;
    m.t_s = t;
    m.b_f = rot_y(pitch).transpose() * (a_n + Vec3(0, 0, kG)) + s.b_accel_bias;
    m.b_omega = Vec3(0, pitch_rate, 0) + s.b_gyro_bias;
    for (int i = 0; i < 3; ++i) {
      m.b_f[i] += s.noise_accel * noise.normal();
      m.b_omega[i] += s.noise_gyro * noise.normal();
    }
    out.push_back(m);
  }
  return out;
}

/// The true foot position of make_straight_walk per sample (n frame, z up) and whether the foot
/// is at rest (not in a swing): the truth a VICON-like detector and stored labels come from.
struct StraightWalkTruth {
  std::vector<Vec3> n_pos;
  std::vector<std::uint8_t> at_rest;
};
inline StraightWalkTruth straight_walk_truth(const WalkSpec& s) {
  StraightWalkTruth out;
  const double dt = 1.0 / s.rate_hz;
  const double stride_s = s.stance_s + s.swing_s;
  const double total = s.rest_s + s.strides * stride_s + s.end_rest_s;
  const auto n = static_cast<std::size_t>(total * s.rate_hz);
  for (std::size_t k = 0; k < n; ++k) {
    const double tw = static_cast<double>(k) * dt - s.rest_s;
    Vec3 p = Vec3::Zero();
    bool rest = true;
    if (tw >= s.strides * stride_s) {
      p.x() = s.strides * s.stride_m;
    } else if (tw >= 0.0) {
      const double done = std::floor(tw / stride_s), in_stride = std::fmod(tw, stride_s) - s.stance_s;
      p.x() = done * s.stride_m;
      if (in_stride > 0.0) {
        const double tau = in_stride / s.swing_s;
        p.x() += s.stride_m * (tau - std::sin(kTwoPi * tau) / kTwoPi);
        p.z() = s.swing_height * (1.0 - std::cos(kTwoPi * tau)) / 2.0;
        rest = false;
      }
    }
    out.n_pos.push_back(p);
    out.at_rest.push_back(rest);
  }
  return out;
}

/// The foot standing still for `seconds`, tilted by `pitch` about y, with optional noise.
inline ImuSeries make_rest(double seconds, double pitch, double noise_accel, double noise_gyro,
                           std::uint64_t seed = 7) {
  WalkSpec s;
  s.rest_s = seconds;
  s.strides = 0;
  s.end_rest_s = 0.0;
  s.noise_accel = noise_accel;
  s.noise_gyro = noise_gyro;
  s.seed = seed;
  ImuSeries out = make_straight_walk(s);
  const Mat3 R = rot_y(pitch);
  for (auto& m : out) m.b_f = R.transpose() * m.b_f;  // noise is isotropic: rotate it along
  return out;
}

}  // namespace pdr::test
