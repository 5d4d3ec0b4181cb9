#pragma once
// PyShoe's VICON trials (Wagstaff, Peretroukhin and Kelly; University of Toronto Foot-Mounted
// Inertial Navigation Dataset, IEEE DataPort doi 10.21227/v1z6-9z84): one MAT v5 file per trial
// (shared/datasets/pyshoe-vicon/README.md, docs/methods/pyshoe.md s1), read through libmatio.
#include <string>

#include "datasets/formats/csv_format.hpp"
#include "datasets/recording.hpp"

namespace pdr::datasets {

/// The detectors whose labels, thresholds and errors each file stores, in `trial_error` order.
inline constexpr const char* kPyshoeDetectors[] = {"shoe", "ared", "amvd", "mbgtd", "vicon"};

/// Reads one trial:
/// - `imu` (N x 6: specific force m/s^2, angular rate rad/s) -> samples, t from `ts` (1 x N, s);
/// - `gt` (N x 3, m) -> TrajectoryTruth per IMU sample (and true_length_m = its horizontal path), VICON room frame, z up, left-handed
///   relative to a right-handed estimate from this IMU (README "Axes, frames");
/// - `zv_<d>_opt` (1 x N integer, nonzero = stance) -> labels["zv_<d>_opt"];
/// - `G_<d>_opt` -> scalars["G_<d>_opt"] (the detector's own unit), `best_error` ->
///   scalars["best_error"], `trial_error` slot d -> scalars["trial_error_<d>"] (m, 2-D ARMSE
///   rounded to mm; slot 2 "trial_error_amvd" is a copy of ARED's, docs/methods/pyshoe.md s1).
/// Labels, thresholds and errors are optional (a file of one's own may hold only imu, ts, gt);
/// imu, ts and gt are required. InputError names the file and the variable.
Recording read_pyshoe_vicon(const std::string& path);

/// The format's description: 200 Hz nominal, and the algorithm defaults of PyShoe's fixed
/// 1/200 s step (it ignores `ts`, docs/methods/pyshoe.md s2).
CsvFormat pyshoe_vicon_format();

}  // namespace pdr::datasets
