#pragma once
// x-io's Fusion AHRS as the release imufusion 1.1.0 (Fusion 6c0de47) computes it: the gyroscope
// offset correction, the complementary filter with acceleration rejection, and the Earth
// acceleration (docs/methods/xio-gait-tracking.md s4-s7). Stage A of x-io's Gait-Tracking: binary32
// throughout, float constants, the fast inverse square root, no FMA (its .cpp is compiled with
// -ffp-contract=off), glibc's atan2f/sinf/cosf. Units are the library's: deg/s, g, s.
#include <array>
#include <cstddef>
#include <vector>

namespace pdr::engine {

using Vec3f = std::array<float, 3>;

/// Unit quaternion (scalar first) of the sensor's orientation in the Earth frame (NWU here).
struct Quatf {
  float w = 1.0f, x = 0.0f, y = 0.0f, z = 0.0f;
};

/// Fusion's 1/sqrt(m) bit-trick approximation (s5.6); relative error up to a few 1e-4.
float fusion_inv_sqrt(float m);

/// Gyroscope offset correction (s4): the offset adapts only after 5 s of quiet samples.
struct FusionOffset {
  explicit FusionOffset(unsigned sample_rate_hz);
  /// Returns the corrected rate u = g - b (with the offset before this sample's update).
  Vec3f update(const Vec3f& gyro_dps);

  float k;           ///< filter coefficient ((2 pi) 0.02 Hz) / fs, in float
  unsigned timeout;  ///< 5 fs quiet samples before b moves
  unsigned counter = 0;
  Vec3f b{};  ///< offset [deg/s]
};

/// The AHRS of s5 (NWU axes, gain 0.5, 10-degree acceleration rejection, no magnetometer).
class FusionAhrs {
 public:
  explicit FusionAhrs(unsigned sample_rate_hz);
  /// s5.3 followed by s5.4's heading zeroing while initialising.
  void update_no_magnetometer(const Vec3f& gyro_dps, const Vec3f& accel_g, float dt_s);
  /// s6: the stored accelerometer rotated into the Earth frame, minus 1 g [g].
  Vec3f earth_acceleration() const;
  const Quatf& q() const { return q_; }
  bool initialising() const { return initialising_; }
  unsigned rejection_timer() const { return timer_; }

 private:
  void zero_heading();

  Quatf q_;
  bool initialising_ = true;
  float ramped_gain_;
  Vec3f A_{};           ///< accelerometer of the last update [g]
  unsigned timer_ = 0;  ///< acceleration rejection timer
  unsigned timeout_;    ///< 5 fs
  bool recovery_ = false;
};

/// Stage A over a whole recording (s4-s7): per sample the AHRS output and 9.81f * e.
struct FusionRun {
  std::vector<Quatf> q;                  ///< after heading zeroing, not renormalised
  std::vector<Vec3f> n_acc_mps2;         ///< Earth acceleration 9.81f * e [m/s^2], NWU
  std::vector<Vec3f> gyro_offset_dps;    ///< offset b after each sample [deg/s]
  std::size_t initialising_samples = 0;  ///< samples that ended with the AHRS initialising
  unsigned max_rejection_timer = 0;
};

/// gyro_dps, accel_g and dt_s per sample (dt_s[0] = 0), all the same length.
FusionRun run_fusion(const std::vector<Vec3f>& gyro_dps, const std::vector<Vec3f>& accel_g,
                     const std::vector<float>& dt_s, unsigned sample_rate_hz);

}  // namespace pdr::engine
