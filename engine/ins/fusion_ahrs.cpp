// Stage A of docs/methods/xio-gait-tracking.md (s4-s7) in binary32. Every expression keeps the documented order and
// grouping, every constant is a float constant, nothing is widened to double, and CMake compiles
// this file with -ffp-contract=off (s1: an FMA changes the result).
#include "engine/ins/fusion_ahrs.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace pdr::engine {

namespace {

constexpr float kPiF = 3.14159265358979323846f;                              // 0x40490FDB
constexpr float kGain = 0.5f;                                                // s5.1
constexpr float kInitialGain = 10.0f;                                        // library constant
constexpr float kInitialisationPeriod = 3.0f;                                // s
constexpr float kRejectionDeg = 10.0f;                                       // acceleration rejection [deg]
constexpr float kOffsetThreshold = 3.0f;                                     // s4 [deg/s]
constexpr float kOffsetCutoff = 0.02f;                                       // s4 [Hz]
constexpr float kDegToRad = kPiF / 180.0f;                                   // D = 0x3C8EFA35
constexpr float kHalfDegToRad = 0.5f * kDegToRad;                            // H = 0x3C0EFA35 (s5.1)
constexpr float kRampStep = (kInitialGain - kGain) / kInitialisationPeriod;  // S = 0x404AAAAB

/// R = (0.5 sin(10 deg))^2 (s5.1); sinf of a float argument, so not constexpr.
float rejection_threshold() {
  const float hr = 0.5f * std::sin(kRejectionDeg * kDegToRad);
  return hr * hr;
}

}  // namespace

float fusion_inv_sqrt(float m) {  // s5.6
  std::int32_t i = 0;
  std::memcpy(&i, &m, sizeof i);
  const std::int32_t j = 0x5F1F1412 - (i >> 1);
  float y = 0.0f;
  std::memcpy(&y, &j, sizeof y);
  return y * (1.69000231f - (((0.714158168f * m) * y) * y));
}

FusionOffset::FusionOffset(unsigned sample_rate_hz)
    : k(((2.0f * kPiF) * kOffsetCutoff) * (1.0f / static_cast<float>(sample_rate_hz))), timeout(5u * sample_rate_hz) {}

Vec3f FusionOffset::update(const Vec3f& gyro_dps) {  // s4 steps 1-4
  const Vec3f u{gyro_dps[0] - b[0], gyro_dps[1] - b[1], gyro_dps[2] - b[2]};
  if (std::fabs(u[0]) > kOffsetThreshold || std::fabs(u[1]) > kOffsetThreshold || std::fabs(u[2]) > kOffsetThreshold) {
    counter = 0;
    return u;
  }
  if (counter < timeout) {
    ++counter;
    return u;
  }
  for (std::size_t a = 0; a < 3; ++a) b[a] = b[a] + (u[a] * k);
  return u;
}

FusionAhrs::FusionAhrs(unsigned sample_rate_hz) : ramped_gain_(kInitialGain), timeout_(5u * sample_rate_hz) {}

void FusionAhrs::update_no_magnetometer(const Vec3f& gyro_dps, const Vec3f& a, float dt_s) {
  static const float kR = rejection_threshold();
  Quatf& q = q_;
  A_ = a;               // s5.3 step 1
  if (initialising_) {  // step 2: the ramp comes before the feedback
    ramped_gain_ = ramped_gain_ - (kRampStep * dt_s);
    if (ramped_gain_ < kGain) {
      ramped_gain_ = kGain;
      initialising_ = false;
      recovery_ = false;
    }
  }
  // Step 3: half gravity in the sensor frame from q before this sample's integration (NWU).
  const float hx = (q.x * q.z) - (q.w * q.y);
  const float hy = (q.y * q.z) + (q.w * q.x);
  const float hz = ((q.w * q.w) - 0.5f) + (q.z * q.z);
  Vec3f e{0.0f, 0.0f, 0.0f};
  if (!(a[0] == 0.0f && a[1] == 0.0f && a[2] == 0.0f)) {  // step 4
    if (timer_ > timeout_) {                              // 4a: recovery resets everything but q
      initialising_ = true;
      ramped_gain_ = kInitialGain;
      A_ = Vec3f{0.0f, 0.0f, 0.0f};
      timer_ = 0;
      recovery_ = true;
    }
    const float s = fusion_inv_sqrt(((a[0] * a[0]) + (a[1] * a[1])) + (a[2] * a[2]));  // 4b
    const float nx = a[0] * s, ny = a[1] * s, nz = a[2] * s;
    const Vec3f c{(ny * hz) - (nz * hy), (nz * hx) - (nx * hz), (nx * hy) - (ny * hx)};  // 4c: cross(n, h)
    const float m2 = ((c[0] * c[0]) + (c[1] * c[1])) + (c[2] * c[2]);                    // 4d
    if (initialising_ || m2 <= kR) {
      e = c;
      if (timer_ >= 10u) timer_ -= 10u;
    } else {
      ++timer_;
    }
  }
  Vec3f v{};  // steps 6-7: rate with feedback, times dt
  for (std::size_t k = 0; k < 3; ++k) v[k] = ((gyro_dps[k] * kHalfDegToRad) + (e[k] * ramped_gain_)) * dt_s;
  // Step 8: q = q + q (x) (0, v), first order.
  const float pw = ((-(q.x * v[0])) - (q.y * v[1])) - (q.z * v[2]);
  const float px = ((q.w * v[0]) + (q.y * v[2])) - (q.z * v[1]);
  const float py = ((q.w * v[1]) - (q.x * v[2])) + (q.z * v[0]);
  const float pz = ((q.w * v[2]) + (q.x * v[1])) - (q.y * v[0]);
  q = Quatf{q.w + pw, q.x + px, q.y + py, q.z + pz};
  const float s = fusion_inv_sqrt((((q.w * q.w) + (q.x * q.x)) + (q.y * q.y)) + (q.z * q.z));  // step 9
  q = Quatf{q.w * s, q.x * s, q.y * s, q.z * s};
  if (initialising_ && !recovery_) zero_heading();  // s5.4
}

void FusionAhrs::zero_heading() {  // s5.5, without renormalising
  Quatf& q = q_;
  const float yaw = std::atan2((q.w * q.z) + (q.x * q.y), (0.5f - (q.y * q.y)) - (q.z * q.z));
  const float half = 0.5f * yaw;
  const float cs = std::cos(half), sn = std::sin(half);
  q = Quatf{(cs * q.w) + (sn * q.z), (cs * q.x) + (sn * q.y), (cs * q.y) - (sn * q.x), (cs * q.z) - (sn * q.w)};
}

Vec3f FusionAhrs::earth_acceleration() const {  // s6
  const Quatf& q = q_;
  const Vec3f& A = A_;
  const float ww = q.w * q.w, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const float ex = 2.0f * (((((ww - 0.5f) + (q.x * q.x)) * A[0]) + ((xy - wz) * A[1])) + ((xz + wy) * A[2]));
  const float ey = 2.0f * ((((xy + wz) * A[0]) + (((ww - 0.5f) + (q.y * q.y)) * A[1])) + ((yz - wx) * A[2]));
  const float ez = 2.0f * ((((xz - wy) * A[0]) + ((yz + wx) * A[1])) + (((ww - 0.5f) + (q.z * q.z)) * A[2]));
  return Vec3f{ex, ey, ez - 1.0f};
}

FusionRun run_fusion(const std::vector<Vec3f>& gyro_dps, const std::vector<Vec3f>& accel_g,
                     const std::vector<float>& dt_s, unsigned sample_rate_hz) {
  constexpr float kG = 9.81f;  // s7: the script's float32 product, 0x411CF5C3
  FusionRun out;
  const std::size_t n = gyro_dps.size();
  out.q.reserve(n);
  out.n_acc_mps2.reserve(n);
  out.gyro_offset_dps.reserve(n);
  FusionOffset offset(sample_rate_hz);
  FusionAhrs ahrs(sample_rate_hz);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3f u = offset.update(gyro_dps[i]);
    ahrs.update_no_magnetometer(u, accel_g[i], dt_s[i]);
    const Vec3f e = ahrs.earth_acceleration();
    out.q.push_back(ahrs.q());
    out.n_acc_mps2.push_back(Vec3f{kG * e[0], kG * e[1], kG * e[2]});
    out.gyro_offset_dps.push_back(offset.b);
    out.initialising_samples += ahrs.initialising() ? 1u : 0u;
    if (ahrs.rejection_timer() > out.max_rejection_timer) out.max_rejection_timer = ahrs.rejection_timer();
  }
  return out;
}

}  // namespace pdr::engine
