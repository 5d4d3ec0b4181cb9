#include "experiments/walk.hpp"

#include <sstream>
#include <stdexcept>

#include "datasets/input_error.hpp"
#include <filesystem>

#include "datasets/formats/plausibility.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "engine/ins/time_step.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/algorithm_params.hpp"
#include "datasets/catalog/format_file.hpp"
#include "experiments/pyshoe_truth.hpp"
#include "experiments/score.hpp"
#include "experiments/truth_report.hpp"

namespace pdr::experiments {

namespace {

/// The algorithm's time settings, read back through its parameters (time_step.hpp).
struct AlgorithmTime {
  double dt = 0.01;
  engine::TimeStepSettings t;
  /// The algorithm has its own time.* policies; without them (XIO) a timestamped run keeps every
  /// row and integrates each recorded step as it is, zero, negative or long.
  bool has_policies = false;
};
AlgorithmTime time_settings(const engine::Algorithm& a) {
  AlgorithmTime r;
  for (const auto& p : a.parameters()) {
    if (p.key == "dt")
      r.dt = p.value_si;
    else if (p.key == "time.use_timestamps")
      r.t.use_timestamps = p.value_si != 0.0;
    else if (p.key == "time.bad_step_policy") {
      r.t.bad_step_policy = static_cast<int>(p.value_si);
      r.has_policies = true;
    } else if (p.key == "time.gap_steps")
      r.t.gap_steps = p.value_si;
    else if (p.key == "time.gap_policy")
      r.t.gap_policy = static_cast<int>(p.value_si);
  }
  return r;
}

nlohmann::json time_report(const std::string& file, const datasets::Recording& rec, const engine::Algorithm& a,
                           std::vector<std::string>& warnings) {
  const auto [dt, t, has_policies] = time_settings(a);
  const auto rep = engine::compute_time_steps(rec.samples, dt, t).report;
  static constexpr const char* kBad[] = {"drop", "nominal", "fail"};
  static constexpr const char* kGap[] = {"integrate", "nominal", "fail"};
  const auto name = [](const char* const* names, int code) { return code >= 0 && code <= 2 ? names[code] : "?"; };
  // "keep": every row is integrated over its recorded step (XIO, docs/methods/xio-gait-tracking.md s3)
  const std::string bad_step = has_policies ? name(kBad, t.bad_step_policy) : "keep";
  const std::string gap = has_policies ? name(kGap, t.gap_policy) : "integrate";
  nlohmann::json gaps = nlohmann::json::array();
  for (const auto& g : rep.longest_gaps) gaps.push_back({{"sample", g.sample}, {"t_s", g.t_s}, {"step_s", g.step_s}});
  if (t.use_timestamps && rep.gaps > 0) {  // fixed-step runs: the loader's timestamp check warns
    std::ostringstream w;
    w << file << ": " << rep.gaps << " time steps longer than " << rep.gap_threshold_s * 1e3 << " ms (longest "
      << rep.max_step_s * 1e3 << " ms); gap policy " << gap;
    warnings.push_back(w.str());
  }
  if (t.use_timestamps && rep.negative_steps > 0)  // zero steps are x-io's duplicated rows: counted in the JSON only
    warnings.push_back(file + ": " + std::to_string(rep.negative_steps) + " time steps backwards; policy " + bad_step);
  return {{"use_timestamps", t.use_timestamps},
          {"nominal_dt_s", dt},
          {"steps", rep.steps},
          {"zero_steps", rep.zero_steps},
          {"negative_steps", rep.negative_steps},
          {"bad_step_policy", bad_step},
          {"gaps", rep.gaps},
          {"gap_threshold_s", rep.gap_threshold_s},
          {"gap_policy", gap},
          {"min_step_s", rep.min_step_s},
          {"max_step_s", rep.max_step_s},
          {"mean_rate_hz", rep.mean_rate_hz},
          {"longest_gaps", gaps}};
}

}  // namespace

namespace {
/// --dataset: a description file, else a catalog name.
DatasetEntry walk_dataset(const std::string& name_or_path) {
  std::error_code ec;
  if (std::filesystem::exists(name_or_path, ec)) return read_dataset_description(name_or_path);
  if (const auto* e = find_dataset(name_or_path)) return *e;
  std::string names;
  for (const auto& x : dataset_catalog()) names += (names.empty() ? "" : ", ") + x.name;
  throw std::invalid_argument("--dataset '" + name_or_path + "' is neither a description file nor a catalog dataset (" +
                              (names.empty() ? "the catalog is empty" : names) + ")");
}
}  // namespace

datasets::LoadedRecording load_walk(const WalkInput& in, std::string* truth_from) {
  datasets::LoadOptions load;
  load.imu = in.imu;
  load.true_length_m = in.true_length_m;
  load.strict_timestamps = in.strict_time;
  load.foot = in.foot;
  std::optional<DeclaredTruth> declared;
  std::string format = in.format;
  if (!in.dataset.empty()) {
    const auto e = walk_dataset(in.dataset);
    if (in.format != "auto")
      throw std::invalid_argument("--dataset " + in.dataset + " brings its format (" + e.format +
                                  "); leave out --format");
    format = e.format;
    declared = truth_for_file(e, in.file);
    if (!declared) {
      std::string patterns;
      for (const auto& p : e.files) patterns += (patterns.empty() ? "" : ", ") + p.pattern;
      throw std::invalid_argument(in.file + " matches none of the files of dataset " + e.name + " (" + patterns +
                                  ", described in " + e.file + ")");
    }
    if (!load.true_length_m) load.true_length_m = declared->length_m;
  }
  select_format(format, load);
  if (!in.config.empty()) {
    load.config = engine::parse_config_code(in.config);
    if (!load.config) throw std::invalid_argument("unknown configuration '" + in.config + "' (C00 .. C33)");
  }
  auto loaded = datasets::load_with_format(in.file, load);
  if (!declared && !in.true_length_m)  // a file of a catalog dataset takes its truth (iez: the course)
    if (const auto* e = catalog_entry_for(in.file, loaded.format.name)) declared = truth_for_file(*e, in.file);
  if (declared) apply_declared_truth(loaded.recording, *declared);
  if (truth_from) {
    const bool own = !std::holds_alternative<std::monostate>(loaded.recording.truth);
    *truth_from = in.true_length_m                      ? "--true-length"
                  : declared && !declared->from.empty() ? "dataset description " + declared->from
                  : own && !in.dataset.empty()          ? "dataset " + in.dataset + ", read by its format"
                  : own                                 ? "the format " + loaded.format.name
                                                        : "none";
  }
  return loaded;
}

SettingNotes configure_walk_algorithm(engine::Algorithm& a, const datasets::CsvFormat* format,
                                      const std::string& params_file, const std::vector<std::string>& assignments,
                                      const datasets::Recording* rec) {
  SettingNotes notes;
  if (!params_file.empty()) notes = apply_algorithm_params(a, load_algorithm_params(params_file));
  if (format) {  // over the file: the recording's own step (walk.hpp)
    const auto more = apply_format_settings(a, *format);
    notes.insert(notes.end(), more.begin(), more.end());
  }
  for (const auto& s : assignments) {
    try {
      apply_assignment(a, s, rec ? &rec->scalars : nullptr);
    } catch (const MissingRecordingValue& e) {  // only thrown with a recording: the file's problem
      throw datasets::InputError(rec->source, 0, e.what());
    }
  }
  return notes;
}

namespace {
/// PyShoe's ARMSE against a per-sample trajectory truth (docs/methods/pyshoe.md s6-s7), at the top level of
/// the record as PyShoe reports it; the ground_truth object carries it too.
void add_pyshoe_metric(nlohmann::json& j, const std::optional<engine::PyshoeScore>& s) {
  if (!s) return;
  j["armse_2d_m"] = s->armse_2d_m;
  j["armse_3d_m"] = s->armse_3d_m;
  j["armse_2d_rounded_m"] = s->armse_2d_rounded_m;
  j["armse_3d_rounded_m"] = s->armse_3d_rounded_m;
  j["align_index"] = s->align_index;
}
}  // namespace

WalkOutcome run_walk(const engine::Algorithm& a, const datasets::Recording& rec, const std::string& file,
                     const std::string& format_name, const std::string& truth_from, const SettingNotes& not_applied) {
  WalkOutcome out;
  out.warnings = not_applied;
  const auto time_steps = time_report(file, rec, a, out.warnings);
  const auto plausible = datasets::assess_plausibility(rec.samples);
  for (const auto& w : plausible.warnings) out.warnings.push_back(file + ": " + w);
  if (!plausible.error.empty()) {  // the cause, not the filter's symptom (a non-finite state)
    out.failure = file + ": " + a.id() + " failed: " + plausible.error;
    return out;
  }
  out.result = a.run(datasets::run_input(rec));
  const auto& result = out.result;
  if (!result.ok()) {
    out.failure = file + ": " + a.id() + " failed: " + result.diag.failure;
    return out;
  }
  const auto scored = score(rec, result);
  const auto& m = scored.walk;
  auto& j = out.record;
  j["file"] = file;
  j["imu"] = rec.imu;
  j["config"] = rec.config ? nlohmann::json(engine::config_code(*rec.config)) : nlohmann::json(nullptr);
  j["format"] = format_name.empty() ? nlohmann::json(nullptr) : nlohmann::json(format_name);
  j["algorithm"] = a.id();
  j["samples"] = rec.samples.size();
  j["stationary_samples"] = result.diag.stance_samples;  // the key README documents; one name per value
  j["updates"] = result.diag.updates;
  j["final_position"] = {m.final_position.x(), m.final_position.y(), m.final_position.z()};
  j["distance_m"] = m.D_E;
  j["EP"] = m.EP ? nlohmann::json(*m.EP) : nlohmann::json(nullptr);
  j["ED"] = m.ED ? nlohmann::json(*m.ED) : nlohmann::json(nullptr);
  if (!m.EP)  // never a default course: say why
    j["EP_ED_missing"] = std::string("no walk length: the truth is ") + datasets::truth_kind(rec.truth) +
                         "; give --true-length M, or truth.length_m in a dataset description (--dataset)";
  j["displacement_2d_m"] = m.D_if;
  j["displacement_3d_m"] = m.displacement_3d;
  j["true_length_m"] = rec.true_length_m ? nlohmann::json(*rec.true_length_m) : nlohmann::json(nullptr);
  j["clipped"] = {{"accel", rec.clipped.accel_samples}, {"gyro", rec.clipped.gyro_samples}};
  j["time_steps"] = time_steps;
  add_pyshoe_metric(j, scored.pyshoe);
  j["ground_truth"] = truth_report(rec, scored.truth);
  if (!truth_from.empty()) j["ground_truth"]["from"] = truth_from;
  j["settings_not_applied"] = not_applied;
  return out;
}

}  // namespace pdr::experiments
