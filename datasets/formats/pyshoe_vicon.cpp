#include "datasets/formats/pyshoe_vicon.hpp"

#include <filesystem>

#include "datasets/formats/catalog_formats.hpp"
#include "datasets/input_error.hpp"
#include "datasets/formats/mat_file.hpp"

namespace pdr::datasets {

Recording read_pyshoe_vicon(const std::string& path) {
  const MatFile mat(path);
  const MatMatrix imu = mat.read_matrix("imu", std::nullopt, 6);
  const std::size_t n = imu.rows;
  if (n < 2)
    throw InputError(path, 0, "variable 'imu' has " + std::to_string(n) + " rows, expected at least 2 samples");
  const std::vector<double> ts = mat.read_vector("ts", n);
  const MatMatrix gt = mat.read_matrix("gt", std::nullopt, 3);
  if (gt.rows != n)
    throw InputError(path, 0,
                     "variable 'gt' has " + std::to_string(gt.rows) + " rows, expected one per IMU sample (" +
                         std::to_string(n) + ")");

  Recording r;
  r.id = recording_id(path, 1, SensorNaming::kSingle);
  r.source = path;
  r.samples.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    auto& s = r.samples[k];
    s.t_s = ts[k];
    s.b_f = {imu(k, 0), imu(k, 1), imu(k, 2)};
    s.b_omega = {imu(k, 3), imu(k, 4), imu(k, 5)};
  }
  TrajectoryTruth truth;
  truth.t_s = ts;
  truth.pos_m.resize(n);
  for (std::size_t k = 0; k < n; ++k) truth.pos_m[k] = {gt(k, 0), gt(k, 1), gt(k, 2)};
  // D_T of EP/ED (eqs. 30-31): the track's horizontal path, drop-out jumps included (README "path m").
  r.true_length_m = horizontal_path_length(truth.pos_m);
  truth.per_imu_sample = true;
  truth.z_up = true;
  truth.left_handed = true;
  truth.frame = "VICON room frame, z up (mirror image of a right-handed z-up estimate: negate y to compare)";
  r.truth = std::move(truth);

  for (std::size_t d = 0; d < std::size(kPyshoeDetectors); ++d) {
    const std::string det = kPyshoeDetectors[d];
    if (const std::string zv = "zv_" + det + "_opt"; mat.has(zv)) {
      const auto v = mat.read_integer_vector(zv, n);
      auto& labels = r.labels[zv];
      labels.resize(n);
      for (std::size_t k = 0; k < n; ++k) labels[k] = v[k] != 0;  // nonzero is stance (docs/methods/pyshoe.md s1)
    }
    if (const std::string g = "G_" + det + "_opt"; mat.has(g)) {
      const double value = mat.read_scalar(g);
      if (!(value > 0.0))
        throw InputError(path, 0,
                         "variable '" + g + "' is " + std::to_string(value) + ", expected a positive threshold");
      r.scalars[g] = value;
    }
  }
  if (mat.has("trial_error")) {
    const auto e = mat.read_vector("trial_error", std::size(kPyshoeDetectors));
    for (std::size_t d = 0; d < e.size(); ++d) r.scalars[std::string("trial_error_") + kPyshoeDetectors[d]] = e[d];
  }
  if (mat.has("best_error")) r.scalars["best_error"] = mat.read_scalar("best_error");
  return r;
}

CsvFormat pyshoe_vicon_format() {
  CsvFormat f;
  f.name = "pyshoe-vicon";
  f.nominal_rate_hz = 200.0;
  // PyShoe integrates with T = 1/200 s whatever `ts` says (docs/methods/pyshoe.md s2); the paper's detector
  // window keeps its 0.1 s (10 samples at the paper's 100 Hz). The alignment takes PyShoe's own
  // start window, the first 20 samples (0.1 s, docs/methods/pyshoe.md s4.2): in 8 of the 56 trials the foot
  // moves before the IEZ filters' default 200 samples (1 s here) are over.
  f.algorithm_settings = {{"dt", "0.005"}, {"alignment.seconds", "0.1"}, {"stance.window_s", "0.1"}};
  return f;
}

}  // namespace pdr::datasets
