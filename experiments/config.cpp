#include "experiments/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"
#include "datasets/catalog/yaml_reader.hpp"
#include "datasets/formats/loader.hpp"
#include "datasets/catalog/format_file.hpp"
#include "experiments/algorithm_config.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "experiments/config_algorithms.hpp"
#include "experiments/config_datasets.hpp"
#include "reports/armse_tables.hpp"
#include "reports/atomic_file.hpp"

namespace pdr::experiments {

namespace fs = std::filesystem;

const char* dataset_kind_name(DatasetKind k) {
  switch (k) {
    case DatasetKind::kSimulated:
      return "simulated";
    case DatasetKind::kReal:
      return "real";
    case DatasetKind::kEmulated:
      return "emulated";
    case DatasetKind::kFiles:
      return "files";
    case DatasetKind::kCatalog:
      return "catalog";
  }
  return "?";
}

std::string fnv1a_hex(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64 offset basis
  for (char c : text) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

using Reader = YamlReader;

std::pair<std::string, std::string> split_cell(const Reader& r, const YAML::Node& n) {
  const auto s = r.as<std::string>(n, "comparison cell");
  const auto at = s.rfind('@');
  if (at == std::string::npos || at == 0) r.fail(n, "a comparison cell is LABEL@CODE (e.g. 15IEZ+ZARU@C03), got " + s);
  return {s.substr(0, at), s.substr(at + 1)};
}

void read_statistics(const Reader& r, const YAML::Node& n, SweepConfig& c) {
  auto& s = c.statistics;
  s.comparison_sets = {"same_algorithm", "same_configuration"};
  if (!n) return;
  r.keys(n, "statistics", {"outliers", "alpha", "comparisons", "all_pairs", "welch_tables"});
  if (n["all_pairs"]) s.all_pairs = r.as<bool>(n["all_pairs"], "all_pairs (true or false)");
  if (n["welch_tables"]) s.welch_tables = r.as<bool>(n["welch_tables"], "welch_tables (true or false)");
  if (const auto& o = n["outliers"]) {
    r.keys(o, "statistics.outliers", {"rule", "k"});
    if (o["rule"]) {
      s.outlier_rule = r.as<std::string>(o["rule"], "outliers.rule");
      if (s.outlier_rule != "none" && s.outlier_rule != "mean_sd" && s.outlier_rule != "median_mad")
        r.fail(o["rule"], "outliers.rule is none, mean_sd or median_mad, got " + s.outlier_rule);
    }
    if (o["k"]) s.outlier_k = r.positive(o["k"], "outliers.k [sd]");
  }
  if (n["alpha"]) {
    s.alpha = r.as<double>(n["alpha"], "alpha");
    if (!(s.alpha > 0.0 && s.alpha < 1.0)) r.fail(n["alpha"], "alpha must lie in (0, 1), got " + n["alpha"].Scalar());
  }
  if (const auto& cmp = n["comparisons"]) {
    if (!cmp.IsSequence()) r.fail(cmp, "comparisons must be a list");
    s.comparison_sets.clear();
    for (const auto& e : cmp) {
      if (e.IsScalar()) {
        const auto set = e.Scalar();
        if (set != "same_algorithm" && set != "same_configuration")
          r.fail(e, "unknown comparison set '" + set +
                        "' (same_algorithm, same_configuration, or {a: LABEL@CODE, b: LABEL@CODE})");
        s.comparison_sets.push_back(set);
        continue;
      }
      r.keys(e, "a comparison", {"a", "b"});
      if (!e["a"] || !e["b"]) r.fail(e, "a comparison needs a and b");
      for (const auto& side : {e["a"], e["b"]}) {
        const auto cell = split_cell(r, side);  // not a structured binding: clang 14 cannot capture one
        const std::string& label = cell.first;
        const std::string& code = cell.second;
        if (std::none_of(c.algorithms.begin(), c.algorithms.end(), [&](const auto& a) { return a.label == label; }))
          r.fail(side, "comparison names algorithm label '" + label + "', which the config does not define");
        const auto rc = engine::parse_config_code(code);
        if (!rc || std::find(c.configurations.begin(), c.configurations.end(), *rc) == c.configurations.end())
          r.fail(side, "comparison names configuration '" + code + "', which is not in configurations");
      }
      s.comparison_pairs.emplace_back(e["a"].Scalar(), e["b"].Scalar());
    }
  }
}

}  // namespace

SweepConfig parse_sweep_config(const std::string& text, const std::string& path,
                               const std::optional<std::string>& data_dir,
                               const std::optional<std::string>& data_root) {
  const Reader r(path, text);
  const YAML::Node root = r.load(text);
  if (!root.IsMap()) r.fail_line(1, "a sweep config is a map with datasets, algorithms, configurations, ...");
  r.keys(root, "the sweep config",
         {"name", "description", "datasets", "algorithms", "configurations", "statistics", "outputs"});
  SweepConfig c;
  c.path = path;
  c.text = text;
  c.name = root["name"] ? r.as<std::string>(root["name"], "name") : fs::path(path).stem().string();
  if (root["description"]) c.description = r.as<std::string>(root["description"], "description");

  const auto& confs = root["configurations"];
  const auto& ds = root["datasets"];
  const bool catalog_only =
      ds && ds.IsSequence() && std::all_of(ds.begin(), ds.end(), [](const YAML::Node& d) {
        return d.IsMap() && (((d["name"] || d["description"]) && !d["kind"]) ||
                             (d["kind"] && !d["config"] && d["kind"].IsScalar() && d["kind"].Scalar() == "files"));
      });
  if (!confs && !catalog_only) r.fail_line(1, "missing configurations (a list of codes C00 .. C33, or all)");
  if (!confs) {
    // described datasets only: each forms its own column
  } else if (confs.IsScalar() && confs.Scalar() == "all") {
    for (int a = 0; a < 4; ++a)
      for (int g = 0; g < 4; ++g) c.configurations.push_back({a, g});
  } else {
    if (!confs.IsSequence() || confs.size() == 0)
      r.fail(confs, "configurations must be a list of codes C00 .. C33, or all");
    for (const auto& x : confs) {
      const auto code = r.as<std::string>(x, "configuration");
      const auto rc = engine::parse_config_code(code);
      if (!rc) r.fail(x, "unknown configuration '" + code + "' (C<a><g>, a and g in 0..3: C00 .. C33)");
      if (std::find(c.configurations.begin(), c.configurations.end(), *rc) != c.configurations.end())
        r.fail(x, "configuration " + code + " listed twice");
      c.configurations.push_back(*rc);
    }
  }

  if (!ds || !ds.IsSequence() || ds.size() == 0) r.fail(ds ? ds : root, "datasets must be a non-empty list");
  const auto proj = project_root(path);
  const auto catalog_root = resolve_data_root(data_root);
  for (const auto& d : ds) c.datasets.push_back(read_dataset(r, d, proj, data_dir, catalog_root));

  const auto& algs = root["algorithms"];
  if (!algs || !algs.IsSequence() || algs.size() == 0)
    r.fail(algs ? algs : root, "algorithms must be a non-empty list");
  std::set<std::string> labels;
  for (const auto& a : algs)
    for (auto& spec : read_algorithm(r, a)) {
      if (!labels.insert(spec.label).second)
        r.fail(a, "label '" + spec.label + "' used twice; give each parameter variant its own label");
      c.algorithms.push_back(std::move(spec));
    }

  read_statistics(r, root["statistics"], c);

  c.outputs.dir = "pdrbench-results/" + c.name;
  if (const auto& o = root["outputs"]) {
    r.keys(o, "outputs", {"dir", "figures", "trajectory_stride"});
    if (o["dir"]) c.outputs.dir = r.as<std::string>(o["dir"], "outputs.dir");
    if (o["figures"]) c.outputs.figures = r.as<bool>(o["figures"], "outputs.figures");
    if (o["trajectory_stride"]) {
      const auto s = r.as<long long>(o["trajectory_stride"], "outputs.trajectory_stride");
      if (s < 1) r.fail(o["trajectory_stride"], "trajectory_stride must be at least 1 sample");
      c.outputs.trajectory_stride = static_cast<std::size_t>(s);
    }
  }
  return c;
}

SweepConfig load_sweep_config(const std::string& path, const std::optional<std::string>& data_dir,
                              const std::optional<std::string>& data_root) {
  std::string text;
  try {
    text = datasets::read_text_file(path);
  } catch (const std::runtime_error&) {
    throw datasets::InputError(path, 0, "cannot read the sweep config");
  }
  return parse_sweep_config(text, path, data_dir, data_root);
}

std::unique_ptr<engine::Algorithm> build_algorithm(const AlgorithmSpec& spec, const datasets::CsvFormat* format,
                                                   const RecordingValues* recording, SettingNotes* not_applied) {
  auto a = make_algorithm_or_throw(spec.id);
  if (format) {
    auto notes = apply_format_settings(*a, *format);
    if (not_applied) not_applied->insert(not_applied->end(), notes.begin(), notes.end());
  }
  for (const auto& [k, v] : spec.parameters) set_field_parameter(*a, k, v, recording);
  return a;
}

}  // namespace pdr::experiments
