#include <iomanip>
#include <iostream>
#include <sstream>

#include "engine/ins/madgwick.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/cli/commands.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "experiments/walk.hpp"
#include "reports/atomic_file.hpp"

namespace pdr::cli {

namespace {
struct WalkOptions {
  experiments::WalkInput input;
  std::string algorithm = "9IEZ";
  std::string trajectory;
  std::vector<std::string> settings;
  std::string params;                 ///< parameter file (configs/algorithms.yaml layout)
  std::optional<double> true_length;  ///< D_T; else the format's truth, else the circuit's 22.1 m
  std::vector<std::string> catalogs;  ///< --catalog folders, for --dataset NAME
};

/// t, the position and the attitude (the unit quaternion of C_nb, body to navigation, w >= 0)
/// per sample, exact doubles.
void write_trajectory(const std::string& path, const datasets::Recording& rec, const engine::RunResult& result) {
  std::ostringstream out;
  out << "t,x,y,z,q_w,q_x,q_y,q_z\n" << std::setprecision(17);
  for (std::size_t k = 0; k < result.n_pos.size(); ++k) {
    out << rec.samples[k].t_s << ',' << result.n_pos[k].x() << ',' << result.n_pos[k].y() << ',' << result.n_pos[k].z();
    const engine::Vec4 q = engine::C_nb_to_quat(result.diag.C_nb.at(k));  // every algorithm gives one per sample
    for (int i = 0; i < 4; ++i) out << ',' << q(i);
    out << '\n';
  }
  reports::write_file_atomic(path, out.str());
}

int run_walk(WalkOptions o) {
  o.input.true_length_m = o.true_length;
  experiments::set_catalog_dirs(o.catalogs);
  auto algorithm = experiments::make_algorithm_or_throw(o.algorithm);  // an unknown id before any reading
  std::string truth_from;
  const auto loaded = experiments::load_walk(o.input, &truth_from);
  const auto notes =
      experiments::configure_walk_algorithm(*algorithm, &loaded.format, o.params, o.settings, &loaded.recording);
  const auto walk =
      experiments::run_walk(*algorithm, loaded.recording, o.input.file, loaded.format.name, truth_from, notes);
  for (const auto& w : walk.warnings) std::cerr << "pdrbench: warning: " << w << "\n";
  if (!walk.failure.empty()) {
    std::cerr << "pdrbench: " << walk.failure << "\n";
    return 2;
  }
  if (!o.trajectory.empty()) write_trajectory(o.trajectory, loaded.recording, walk.result);
  std::cout << walk.record.dump() << "\n";
  return 0;
}
}  // namespace

void add_walk_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<WalkOptions>();
  auto* sub = app.add_subcommand("walk", "Reconstruct one recording and print its metrics as JSON");
  sub->add_option("FILE", o->input.file, "Recording (a CSV in one of the --format layouts)")->required();
  sub->add_option("--imu", o->input.imu, "IMU of a prototype file (1 or 2); gaitmap: 1 left, 2 right foot")
      ->check(CLI::Range(1, 2));
  sub->add_option("--algorithm,-a", o->algorithm, "Registered algorithm id (see `pdrbench algorithms`)");
  sub->add_option("--config,-c", o->input.config, "Range configuration C<a><g>, overriding the file name");
  sub->add_option(
      "--format", o->input.format,
      "File format: auto (the one whose columns fit the header; *.mat: pyshoe-vicon), iez, xio, si, a catalog dataset "
      "(gdin, gaitmap, fgo, pyshoe-vicon; see `pdrbench datasets`), or a format description (YAML) file");
  sub->add_option(
      "--dataset", o->input.dataset,
      "A dataset description (YAML) file or catalog name: its format, and the truth of the file of it FILE matches");
  sub->add_option("--catalog", o->catalogs,
                  "Also read the dataset descriptions (*.yaml) of this folder (repeatable; also PDR_CATALOG)");
  sub->add_option("--params", o->params, "Algorithm parameter file in field units (e.g. configs/algorithms.yaml)");
  sub->add_option("--set", o->settings, "Algorithm parameter key=value in its field unit (repeatable)");
  sub->add_option("--true-length", o->true_length, "True length of the walk D_T [m]")->check(CLI::PositiveNumber);
  sub->add_option("--trajectory", o->trajectory,
                  "Write t,x,y,z [s, m] and the attitude q_w,q_x,q_y,q_z (body to navigation) per sample to this CSV");
  sub->add_flag("--strict-time", o->input.strict_time, "Timestamps going back or jumping are an error, not a warning");
  sub->callback([o, &exit_code] { exit_code = run_walk(*o); });
}

}  // namespace pdr::cli
