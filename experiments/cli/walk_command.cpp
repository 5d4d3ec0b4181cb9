#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "datasets/input_error.hpp"
#include "datasets/loader.hpp"
#include "engine/metrics.hpp"
#include "experiments/truth_metrics.hpp"
#include "engine/time_step.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/algorithm_params.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/format_file.hpp"
#include "experiments/truth_report.hpp"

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
  std::string params;  ///< parameter file (configs/algorithms.yaml layout)
  std::optional<double> true_length;  ///< D_T; else the format's truth, else the circuit's 22.1 m
  bool strict_time = false;
};

/// The algorithm's time settings, read back through its parameters (time_step.hpp).
std::pair<double, engine::TimeStepSettings> time_settings(const engine::Algorithm& a) {
  double dt = 0.01;
  engine::TimeStepSettings t;
  for (const auto& p : a.parameters()) {
    if (p.key == "dt") dt = p.value_si;
    else if (p.key == "time.use_timestamps") t.use_timestamps = p.value_si != 0.0;
    else if (p.key == "time.bad_step_policy") t.bad_step_policy = static_cast<int>(p.value_si);
    else if (p.key == "time.gap_steps") t.gap_steps = p.value_si;
    else if (p.key == "time.gap_policy") t.gap_policy = static_cast<int>(p.value_si);
  }
  return {dt, t};
}

nlohmann::json time_report(const std::string& file, const datasets::Recording& rec, const engine::Algorithm& a) {
  const auto [dt, t] = time_settings(a);
  const auto rep = engine::compute_time_steps(rec.samples, dt, t).report;
  static constexpr const char* kBad[] = {"drop", "nominal", "fail"};
  static constexpr const char* kGap[] = {"integrate", "nominal", "fail"};
  const auto name = [](const char* const* names, int code) { return code >= 0 && code <= 2 ? names[code] : "?"; };
  nlohmann::json gaps = nlohmann::json::array();
  for (const auto& g : rep.longest_gaps) gaps.push_back({{"sample", g.sample}, {"t_s", g.t_s}, {"step_s", g.step_s}});
  if (t.use_timestamps && rep.gaps > 0)  // fixed-step runs: the loader's timestamp check warns
    std::cerr << "pdrbench: warning: " << file << ": " << rep.gaps << " time steps longer than "
              << rep.gap_threshold_s * 1e3 << " ms (longest " << rep.max_step_s * 1e3 << " ms); "
              << "gap policy " << name(kGap, t.gap_policy) << "\n";
  if (t.use_timestamps && rep.negative_steps > 0)  // zero steps are x-io's duplicated rows: counted in the JSON only
    std::cerr << "pdrbench: warning: " << file << ": " << rep.negative_steps << " time steps backwards; "
              << "policy " << name(kBad, t.bad_step_policy) << "\n";
  return {{"use_timestamps", t.use_timestamps}, {"nominal_dt_s", dt}, {"steps", rep.steps},
          {"zero_steps", rep.zero_steps}, {"negative_steps", rep.negative_steps},
          {"bad_step_policy", name(kBad, t.bad_step_policy)}, {"gaps", rep.gaps},
          {"gap_threshold_s", rep.gap_threshold_s}, {"gap_policy", name(kGap, t.gap_policy)},
          {"min_step_s", rep.min_step_s}, {"max_step_s", rep.max_step_s}, {"mean_rate_hz", rep.mean_rate_hz},
          {"longest_gaps", gaps}};
}

/// PyShoe's ARMSE against a trajectory truth (issue 15; the ground_truth object of issue 14
/// may absorb these keys).
void add_pyshoe_metric(nlohmann::json& j, const datasets::Recording& rec, const engine::RunResult& result) {
  const auto s = experiments::pyshoe_truth_score(rec, result);
  if (!s) return;
  j["armse_2d_m"] = s->armse_2d_m;
  j["armse_3d_m"] = s->armse_3d_m;
  j["armse_2d_rounded_m"] = s->armse_2d_rounded_m;
  j["armse_3d_rounded_m"] = s->armse_3d_rounded_m;
  j["align_index"] = s->align_index;
}

int run_walk(const WalkOptions& o) {
  datasets::LoadOptions load;
  load.imu = o.imu;
  load.true_length_m = o.true_length;
  load.strict_timestamps = o.strict_time;
  experiments::select_format(o.format, load);
  if (!o.config.empty()) {
    load.config = engine::parse_config_code(o.config);
    if (!load.config) throw std::invalid_argument("unknown configuration '" + o.config + "' (C00 .. C33)");
  }
  auto algorithm = experiments::make_algorithm_or_throw(o.algorithm);
  const auto loaded = datasets::load_with_format(o.file, load);
  const auto& rec = loaded.recording;
  experiments::apply_format_settings(*algorithm, loaded.format);  // the format's defaults first
  if (!o.params.empty()) experiments::apply_algorithm_params(*algorithm, experiments::load_algorithm_params(o.params));
  for (const auto& s : o.settings) {
    try {
      experiments::apply_assignment(*algorithm, s, &rec.scalars);
    } catch (const std::invalid_argument& e) {  // a recording value it names is missing: the file's problem
      if (s.find('=') != std::string::npos && experiments::names_a_value(s.substr(s.find('=') + 1)))
        throw datasets::InputError(o.file, 0, e.what());
      throw;
    }
  }
  const auto time_steps = time_report(o.file, rec, *algorithm);
  const auto result = algorithm->run(datasets::run_input(rec));
  if (!result.ok()) {
    std::cerr << "pdrbench: " << o.file << ": " << algorithm->id() << " failed: " << result.diag.failure << "\n";
    return 2;
  }
  const auto m = engine::compute_metrics(result.n_pos, rec.true_length_m);
  nlohmann::json j;
  j["file"] = o.file;
  j["imu"] = rec.imu;
  j["config"] = rec.config ? nlohmann::json(engine::config_code(*rec.config)) : nlohmann::json(nullptr);
  j["format"] = loaded.format.name;
  j["algorithm"] = algorithm->id();
  j["samples"] = rec.samples.size();
  j["stationary_samples"] = result.diag.stance_samples;
  j["stance_samples"] = result.diag.stance_samples;
  j["updates"] = result.diag.updates;
  j["final_position"] = {m.final_position.x(), m.final_position.y(), m.final_position.z()};
  j["distance_m"] = m.D_E;
  j["EP"] = m.EP;
  j["ED"] = m.ED;
  j["displacement_2d_m"] = m.D_if;
  j["displacement_3d_m"] = m.displacement_3d;
  j["true_length_m"] = rec.true_length_m;
  j["clipped"] = {{"accel", rec.clipped.accel_samples}, {"gyro", rec.clipped.gyro_samples}};
  j["time_steps"] = time_steps;
  add_pyshoe_metric(j, rec, result);
  j["ground_truth"] = experiments::truth_report(rec, result);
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
  sub->add_option("FILE", o->file, "Recording (a CSV in one of the --format layouts)")->required();
  sub->add_option("--imu", o->imu, "IMU of a prototype file (1 or 2); gaitmap: 1 left, 2 right foot")->check(CLI::Range(1, 2));
  sub->add_option("--algorithm,-a", o->algorithm, "Registered algorithm id (see `pdrbench algorithms`)");
  sub->add_option("--config,-c", o->config, "Range configuration C<a><g>, overriding the file name");
  sub->add_option("--format", o->format, "File format: auto, iez, xio, si, a catalog dataset (gdin, gaitmap, fgo, pyshoe-vicon; see `pdrbench datasets`), or a format description (YAML) file");
  sub->add_option("--params", o->params, "Algorithm parameter file in field units (e.g. configs/algorithms.yaml)");
  sub->add_option("--set", o->settings, "Algorithm parameter key=value in its field unit (repeatable)");
  sub->add_option("--true-length", o->true_length, "True length of the walk D_T [m]")->check(CLI::PositiveNumber);
  sub->add_option("--trajectory", o->trajectory, "Write t,x,y,z per sample to this CSV");
  sub->add_flag("--strict-time", o->strict_time, "Timestamps going back or jumping are an error, not a warning");
  sub->callback([o, &exit_code] { exit_code = run_walk(*o); });
}

}  // namespace pdr::cli
