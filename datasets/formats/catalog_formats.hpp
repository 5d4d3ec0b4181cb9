#pragma once
// Other labs' foot-mounted recordings with ground truth: the CSV layouts of the gdin,
// gaitmap and fgo datasets as CsvFormats, and the readers of their ground truth, each from the
// file the dataset's README names beside the IMU file. Every truth is brought into a
// right-handed z-up frame in metres, the engine's navigation-frame convention.
#include <string>
#include <string_view>

#include "datasets/formats/csv_format.hpp"
#include "datasets/ground_truth.hpp"

namespace pdr::datasets {

/// gdin (shared/datasets/gdin/README.md): layout A (scaledAccel in g, scaledGyro in rad/s,
/// 200 Hz) or layout B (estCompensatedAccel in m/s^2, estAngularRate in rad/s, 250 Hz), told
/// apart by the header (the first line of `text`). The sensor reads -1 g on z at rest (z down):
/// y and z of both sensors are negated (a 180 degree turn about x), so the body frame is z up.
/// InputError naming line 1 when the header is neither layout.
CsvFormat gdin_format(std::string_view text, const std::string& file);
/// gaitmap's imu_sample.csv: two header rows, sample numbers at 204.8 Hz, m/s^2 and deg/s in
/// gaitmap's z-up foot frame; imu 1 = left_sensor, 2 = right_sensor.
CsvFormat gaitmap_format(int imu);
/// fgo's imuMeasLeft.csv / imuMeasRight.csv: time_index at 60 Hz, m/s^2, rad/s, z up.
CsvFormat fgo_format();

/// gdin `<walk>.gcp.csv`: header stride,x_m,y_m,valid; strides consecutive from 0. A gap in
/// the stride numbers, an invalid or non-finite row: InputError naming file:line.
FootstepTruth read_gcp_csv(const std::string& path);
/// gaitmap mocap_sample.csv: the toe marker of `foot` ("L" or "R"), mm -> m, 100 Hz, z up; the
/// toe is the marker the owners' score uses.
TrajectoryTruth read_gaitmap_mocap(const std::string& path, const std::string& foot);
/// fgo positionGt.csv: pos_<foot>_x/y/z (foot "left" or "right") per IMU sample at 60 Hz; the
/// file's frame is z down ("Meas and GT are in z-axis down"), converted to z up as (x, -y, -z),
/// the proper rotation the owners' FGO applies to compare with it.
TrajectoryTruth read_fgo_truth(const std::string& path, const std::string& foot);

/// Throws InputError (file, 0) when a truth that must cover the IMU series ends earlier than
/// its last sample by more than two truth sample periods (gaitmap's 3,870 motion-capture
/// samples end 1.1 periods before its 7,928 IMU samples).
void check_truth_covers(const TrajectoryTruth& truth, double imu_end_s, const std::string& file);

/// Horizontal length of a trajectory or of a footstep path [m] (the walk's D_T).
double horizontal_path_length(const std::vector<engine::Vec3>& p);

}  // namespace pdr::datasets
