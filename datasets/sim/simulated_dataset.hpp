#pragma once
// The embedded dataset: simulated walks in the prototype's format, with their truth
// (docs/methods/simulator.md). Pure: nothing here touches files (sim_writer.hpp writes them).
//
// Walk `index` of `seed` depends only on (seed, index, config, regime, length, settings), so
// walks can be generated in any order and on any number of threads.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "datasets/formats/iez_csv.hpp"
#include "datasets/recording.hpp"
#include "datasets/sim/mpu6050_model.hpp"
#include "datasets/sim/walk_plan.hpp"

namespace pdr::datasets::sim {

struct SimulatorSettings {
  GaitSettings gait = kDefaultGait;
  RegimeSettings seed_regime = kSeedRegime;
  RegimeSettings normal_regime = kNormalRegime;
  SensorSettings sensor = kDefaultSensor;
  /// true: walk i is the same physical walk (motion, errors, noise) in every configuration,
  /// like range emulation; false (default): each configuration gets its own walks, as the
  /// paper's 30 walks per configuration were separate walks.
  bool same_walks_across_configs = false;
};
inline constexpr SimulatorSettings kDefaultSimulator{};

struct SimulationRequest {
  engine::RangeConfig config{3, 3};  ///< both IMUs of a walk share it, as in the real files
  std::uint64_t seed = 1;
  int walks = 30;
  int first_index = 1;  ///< walks first_index .. first_index + walks - 1
  Regime regime = Regime::kSeed;
  double length_m = 22.1;  ///< perimeter of the closed rectangular course [m]
  SimulatorSettings settings = kDefaultSimulator;
};

/// Truth of one walk.
struct WalkTruth {
  double length_m = 0.0;       ///< the course perimeter, the walk's D_T as in the paper (the foot cuts the corners) [m]
  double path_length_m = 0.0;  ///< horizontal path of the sensor point at 100 Hz (about 21.3 m of 22.1) [m]
  double speed_mps = 0.0;      ///< length / walking time
  double walking_time_s = 0.0;  ///< first heel-off to last foot-flat [s]
  int strides = 0;
  engine::Vec3 start = engine::Vec3::Zero(), end = engine::Vec3::Zero();
  std::vector<double> t_s;          ///< at the samples [s from the first sample]
  std::vector<engine::Vec3> n_pos;  ///< sensor point at the samples [m]
};

struct SimulatedWalk {
  std::string name;          ///< conf-<AGAG>-sim<seed>-<NN>.csv
  std::vector<IezRow> rows;  ///< both IMUs, raw counts
  WalkTruth truth;
  std::array<ImuErrors, 2> errors;  ///< drawn for IMU 1 and 2
  FootPath path;
};

/// One walk, both IMUs.
SimulatedWalk simulate_walk(const SimulationRequest& request, int index);

/// Recording of one IMU (1 or 2) of a simulated walk, with true_length_m set.
Recording to_recording(const SimulatedWalk& walk, int imu, engine::RangeConfig config);

/// Recordings of walks first_index .. first_index + walks - 1, both IMUs (walk order, IMU 1
/// then 2), no files written. Runs serially; for threads call simulate_walk per index.
std::vector<Recording> simulate_recordings(const SimulationRequest& request);

/// conf-<AGAG>-sim<seed>-<NN>.csv
std::string walk_file_name(engine::RangeConfig config, std::uint64_t seed, int index);

}  // namespace pdr::datasets::sim
