#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "datasets/loader.hpp"
#include "engine/metrics.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/cli/commands.hpp"

namespace pdr::cli {

namespace {
struct WalkOptions {
  std::string file;
  int imu = 1;
  std::string algorithm = "9IEZ";
  std::string config;
  std::string format = "auto";
  std::string trajectory;
  std::vector<std::string> settings;
  double true_length = 22.1;
};

int run_walk(const WalkOptions& o) {
  auto algorithm = experiments::make_algorithm_or_throw(o.algorithm);
  for (const auto& s : o.settings) experiments::apply_assignment(*algorithm, s);
  datasets::LoadOptions load;
  load.imu = o.imu;
  load.true_length_m = o.true_length;
  const auto format = datasets::parse_file_format(o.format);
  if (!format) throw std::invalid_argument("unknown --format '" + o.format + "' (auto, iez, si)");
  load.format = *format;
  if (!o.config.empty()) {
    load.config = engine::parse_config_code(o.config);
    if (!load.config) throw std::invalid_argument("unknown configuration '" + o.config + "' (C00 .. C33)");
  }
  const auto rec = datasets::load_recording(o.file, load);
  const auto result = algorithm->run(rec.samples);
  if (!result.ok()) {
    std::cerr << "pdrbench: " << o.file << ": " << algorithm->id() << " failed: " << result.diag.failure << "\n";
    return 2;
  }
  const auto m = engine::compute_metrics(result.n_pos, rec.true_length_m);
  nlohmann::json j;
  j["file"] = o.file;
  j["imu"] = rec.imu;
  j["config"] = rec.config ? nlohmann::json(engine::config_code(*rec.config)) : nlohmann::json(nullptr);
  j["algorithm"] = algorithm->id();
  j["samples"] = rec.samples.size();
  j["stationary_samples"] = result.diag.stance_samples;
  j["updates"] = result.diag.updates;
  j["final_position"] = {m.final_position.x(), m.final_position.y(), m.final_position.z()};
  j["distance_m"] = m.D_E;
  j["EP"] = m.EP;
  j["ED"] = m.ED;
  j["displacement_2d_m"] = m.D_if;
  j["displacement_3d_m"] = m.displacement_3d;
  j["true_length_m"] = rec.true_length_m;
  j["clipped"] = {{"accel", rec.clipped.accel_samples}, {"gyro", rec.clipped.gyro_samples}};
  if (!o.trajectory.empty()) {
    const std::string tmp = o.trajectory + ".tmp";
    {
      std::ofstream out(tmp);
      if (!out) throw std::runtime_error("cannot write trajectory to " + o.trajectory);
      out << "t,x,y,z\n" << std::setprecision(17);
      for (std::size_t k = 0; k < result.n_pos.size(); ++k)
        out << rec.samples[k].t_s << ',' << result.n_pos[k].x() << ',' << result.n_pos[k].y() << ','
            << result.n_pos[k].z() << '\n';
      if (!out) throw std::runtime_error("error writing trajectory to " + o.trajectory);
    }
    std::rename(tmp.c_str(), o.trajectory.c_str());
  }
  std::cout << j.dump() << "\n";
  return 0;
}
}  // namespace

void add_walk_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<WalkOptions>();
  auto* sub = app.add_subcommand("walk", "Reconstruct one recording and print its metrics as JSON");
  sub->add_option("FILE", o->file, "Recording (prototype CSV or SI CSV with a header)")->required();
  sub->add_option("--imu", o->imu, "IMU of a prototype file (1 or 2)")->check(CLI::Range(1, 2));
  sub->add_option("--algorithm,-a", o->algorithm, "Registered algorithm id (see `pdrbench algorithms`)");
  sub->add_option("--config,-c", o->config, "Range configuration C<a><g>, overriding the file name");
  sub->add_option("--format", o->format, "File format: auto, iez, si");
  sub->add_option("--set", o->settings, "Algorithm parameter key=value in its field unit (repeatable)");
  sub->add_option("--true-length", o->true_length, "True length of the walk D_T [m]")->check(CLI::PositiveNumber);
  sub->add_option("--trajectory", o->trajectory, "Write t,x,y,z per sample to this CSV");
  sub->callback([o, &exit_code] { exit_code = run_walk(*o); });
}

}  // namespace pdr::cli
