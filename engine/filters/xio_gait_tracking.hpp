#pragma once
// x-io's Gait-Tracking (revision 85ad848 with imufusion 1.1.0), docs/methods/xio-gait-tracking.md: stage A
// (engine/ins/fusion_ahrs.hpp, binary32) gives the Earth acceleration; stage B (here, binary64 as the
// script's numpy code) detects moving samples with margins, integrates the velocity within each
// moving run, removes a linear velocity drift per moving period and integrates the position.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/ins/fusion_ahrs.hpp"
#include "engine/types.hpp"

namespace pdr::engine {

/// A moving period (s10): start = last stationary sample before it, stop = its last moving sample.
struct MovingPeriod {
  std::size_t start = 0, stop = 0;
  bool operator==(const MovingPeriod&) const = default;
};

/// The recording in the library's units, as the script hands it over (s2-s3).
struct XioInput {
  std::vector<double> t_s;      ///< timestamps [s]
  std::vector<Vec3f> gyro_dps;  ///< float(parsed deg/s)
  std::vector<Vec3f> accel_g;   ///< float(parsed g)
};

struct XioTrace {
  FusionRun fusion;                   ///< stage A per sample
  std::vector<double> dt_s;           ///< dt[0] = 0, dt[i] = t[i] - t[i-1] (s3)
  std::vector<std::uint8_t> moving;   ///< s8 after both margin passes
  std::vector<MovingPeriod> periods;  ///< s10
  std::vector<Vec3> n_vel_raw;        ///< s9, before drift removal [m/s]
  std::vector<Vec3> n_vel;            ///< s11, after drift removal [m/s]
  std::vector<Vec3> n_pos;            ///< s12 [m], NWU frame of the AHRS, p[0] = 0
};

/// s8: |acc| > 3 m/s^2, then the two in-place margin passes of `margin` samples.
std::vector<std::uint8_t> xio_moving(const std::vector<Vec3>& n_acc_mps2, std::size_t margin);

/// s10: periods from the appended difference of the moving mask.
std::vector<MovingPeriod> xio_moving_periods(const std::vector<std::uint8_t>& moving);

/// The whole method. dt_s: step into each sample (dt[0] = 0), used by both stages.
XioTrace xio_gait_tracking(const XioInput& in, const std::vector<double>& dt_s, unsigned sample_rate_hz);

}  // namespace pdr::engine
