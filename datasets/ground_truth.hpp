#pragma once
// What a dataset knows about the true motion, loaded beside the IMU series. One of:
// a trajectory (position per sample, with time), footsteps (floor positions per stride number),
// a closed loop (the foot ends where it started), or only a known walk length. The metrics that
// compare an estimate with each kind are pure functions in engine/ (they take plain vectors).
#include <string>
#include <variant>
#include <vector>

#include "engine/types.hpp"

namespace pdr::datasets {

/// Motion capture or similar: positions with their own timestamps.
struct TrajectoryTruth {
  std::vector<double> t_s;          ///< [s], on the IMU's clock
  std::vector<engine::Vec3> pos_m;  ///< [m], the truth's own frame
  bool per_imu_sample = false;      ///< sample k belongs to IMU sample k (same length)
  bool z_up = true;                 ///< the frame's z axis points up
  bool left_handed = false;         ///< mirror image of a right-handed frame (PyShoe's VICON: negate y to compare)
  std::string frame;                ///< e.g. "VICON room frame, z up"
};

/// Measured floor positions of the instrumented foot's footfalls, one per stride number.
struct FootstepTruth {
  std::vector<int> stride;          ///< stride numbers, consecutive from the first
  std::vector<engine::Vec3> pos_m;  ///< [m] (z 0 on a flat floor)
  std::string frame;
};

/// The foot ends where it started (x-io's walks, the paper's course).
struct ClosedLoopTruth {};

/// Only the walk's length is known [m] (EP and ED of the paper's eqs. 30-31).
struct LengthTruth {
  double length_m = 0.0;
  bool closed_loop = false;
};

using GroundTruth = std::variant<std::monostate, TrajectoryTruth, FootstepTruth, ClosedLoopTruth, LengthTruth>;

/// "none", "trajectory", "footsteps", "closed_loop", "length".
inline const char* truth_kind(const GroundTruth& g) {
  static constexpr const char* kNames[] = {"none", "trajectory", "footsteps", "closed_loop", "length"};
  return kNames[g.index()];
}

}  // namespace pdr::datasets
