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

std::vector<int> read_imus(const Reader& r, const YAML::Node& n) {
  if (!n) return {1};
  if (!n.IsSequence() || n.size() == 0) r.fail(n, "imus must be a list such as [1] or [1, 2]");
  std::vector<int> imus;
  for (const auto& x : n) {
    const int imu = r.as<int>(x, "imus");
    if (imu != 1 && imu != 2) r.fail(x, "imus: an IMU is 1 or 2, got " + x.Scalar());
    if (std::find(imus.begin(), imus.end(), imu) != imus.end()) r.fail(x, "imus: IMU " + x.Scalar() + " listed twice");
    imus.push_back(imu);
  }
  return imus;
}

fs::path project_root(const fs::path& config_file) {
  std::error_code ec;
  auto dir = fs::absolute(config_file, ec).parent_path();
  for (auto d = dir; !d.empty(); d = d.parent_path()) {
    if (fs::exists(d / ".git", ec)) return d;
    if (d == d.parent_path()) break;
  }
  return dir;
}

/// A described dataset's files, or the first problem of its patterns (at the description's line).
void add_described_files(DatasetSpec& d, const DatasetEntry& e, const std::string& data_root) {
  const auto found = find_dataset_files(e, data_root);
  if (!found.problems.empty()) {
    const auto& p = found.problems.front();
    throw datasets::InputError(
        e.file, p.line,
        p.text +
            (e.folder.empty()
                 ? ""
                 : " (the data root is " + data_root +
                       ": set it with --data-root DIR or PDR_DATA_ROOT; `pdrbench datasets` lists what is found)"));
  }
  for (const auto& f : found.files) d.files.push_back({f.path, f.truth});
}

DatasetSpec described_dataset(const YAML::Node& n, std::shared_ptr<const DatasetEntry> e) {
  DatasetSpec d;
  d.line = Reader::line_of(n);
  d.kind = DatasetKind::kCatalog;
  d.catalog = e->name;
  d.format = e->format;
  d.imus = e->imus;
  d.align_stride = e->truth.align_stride;
  d.entry = std::move(e);
  return d;
}

/// {name: gdin}: a catalog dataset, its files found below the data root.
DatasetSpec read_catalog_dataset(const Reader& r, const YAML::Node& n, const std::string& data_root) {
  r.keys(n, "a catalog dataset", {"name"});
  const auto name = r.as<std::string>(n["name"], "name");
  const auto* e = find_dataset(name);
  if (!e) {
    std::string names;
    for (const auto& x : dataset_catalog()) names += (names.empty() ? "" : ", ") + x.name;
    std::string dirs;
    for (const auto& x : catalog_dirs()) dirs += (dirs.empty() ? "" : ", ") + x;
    r.fail(n["name"], "unknown dataset '" + name + "' (the catalog has " + (names.empty() ? "none" : names) +
                          "; searched " + (dirs.empty() ? "no folder" : dirs) +
                          "; add a folder with --catalog DIR or PDR_CATALOG, or name a file with {description: FILE})");
  }
  auto d = described_dataset(n, std::make_shared<const DatasetEntry>(*e));
  const auto found = find_dataset_files(*e, data_root);
  if (found.files.empty())
    r.fail(n["name"],
           "no files of dataset " + name + " in " + found.dir +
               " (set the data root with --data-root DIR or PDR_DATA_ROOT; `pdrbench datasets` lists what is found)");
  add_described_files(d, *e, data_root);
  return d;
}

/// {description: my-walks.yaml}: a description file, relative to the sweep's folder.
DatasetSpec read_description_dataset(const Reader& r, const YAML::Node& n, const std::string& data_root) {
  r.keys(n, "a described dataset", {"description"});
  auto path = r.as<std::string>(n["description"], "description");
  if (!fs::path(path).is_absolute()) path = (fs::path(r.file()).parent_path() / path).lexically_normal().string();
  std::error_code ec;
  if (fs::is_directory(path, ec))
    r.fail(n["description"], path + " is a folder; description names a dataset description (YAML) file");
  if (!fs::is_regular_file(path, ec)) r.fail(n["description"], "dataset description " + path + " does not exist");
  auto e = std::make_shared<const DatasetEntry>(read_dataset_description(path));
  auto d = described_dataset(n, e);
  add_described_files(d, *e, data_root);
  return d;
}

DatasetSpec read_dataset(const Reader& r, const YAML::Node& n, const fs::path& root,
                         const std::optional<std::string>& data_dir, const std::string& data_root) {
  if (n.IsMap() && n["name"] && !n["kind"]) return read_catalog_dataset(r, n, data_root);
  if (n.IsMap() && n["description"] && !n["kind"]) return read_description_dataset(r, n, data_root);
  DatasetSpec d;
  d.line = Reader::line_of(n);
  if (!n.IsMap() || !n["kind"])
    r.fail(n,
           "each dataset needs a kind (simulated, real, emulated, files), the name of a catalog dataset or a "
           "description file ({description: FILE})");
  const auto kind = r.as<std::string>(n["kind"], "kind");
  if (kind == "simulated") {
    d.kind = DatasetKind::kSimulated;
    r.keys(n, "a simulated dataset", {"kind", "walks", "seed", "regime", "length", "imus"});
    if (n["walks"]) {
      const auto w = r.as<long long>(n["walks"], "walks");
      if (w < 1) r.fail(n["walks"], "walks must be at least 1, got " + n["walks"].Scalar());
      d.walks = static_cast<std::size_t>(w);
    }
    if (n["seed"]) d.seed = r.as<std::uint64_t>(n["seed"], "seed");
    if (n["regime"]) {
      d.regime = r.as<std::string>(n["regime"], "regime");
      if (d.regime != "seed" && d.regime != "normal") r.fail(n["regime"], "regime is seed or normal, got " + d.regime);
    }
    if (n["length"]) d.length_m = r.positive(n["length"], "length [m]");
  } else if (kind == "real" || kind == "emulated") {
    d.kind = kind == "real" ? DatasetKind::kReal : DatasetKind::kEmulated;
    r.keys(n, "a " + kind + " dataset", {"kind", "path", "imus", "true_length"});
    std::string path = "../shared/datasets/iez";
    if (n["path"]) path = r.as<std::string>(n["path"], "path");
    if (data_dir) {
      d.path = *data_dir;
    } else {
      d.path = fs::path(path).is_absolute() ? path : (root / path).lexically_normal().string();
    }
    std::error_code ec;
    if (!fs::is_directory(d.path, ec))
      r.fail(n["path"] ? n["path"] : n, "data folder " + d.path + " does not exist" +
                                            (data_dir ? " (from --data)" : " (use --data DIR to point elsewhere)"));
    if (n["true_length"]) d.true_length_m = r.positive(n["true_length"], "true_length [m]");
    // The prototype's walks: the course of the paper's own description (configs/datasets/iez.yaml).
    else if (const auto* iez = find_dataset("iez"))
      d.true_length_m = iez->truth.length_m;
  } else if (kind == "files") {
    // The keys of a dataset description (dataset_catalog.hpp), relative to the project root, plus
    // `config`: the configuration column its walks appear in; without, a column of its own.
    auto e = read_description_node(r, n, root.string(), {"kind", "config"});
    if (!n["config"] && e.name.empty())
      r.fail(n, "a files dataset without config forms a column of its own: give it a name");
    if (e.name.empty()) e.name = "files";
    if (data_dir)  // --data: the listed files' names, in that folder
      for (auto& f : e.files) f.pattern = (fs::path(*data_dir) / fs::path(f.pattern).filename()).string();
    auto entry = std::make_shared<const DatasetEntry>(std::move(e));
    d = described_dataset(n, entry);
    add_described_files(d, *entry, data_root);
    if (n["config"]) {
      d.kind = DatasetKind::kFiles;
      const auto code = engine::parse_config_code(r.as<std::string>(n["config"], "config"));
      if (!code) r.fail(n["config"], "config is C<a><g> with range indices 0..3, got " + n["config"].Scalar());
      d.config = *code;
    }
    return d;
  } else {
    r.fail(n["kind"], "unknown dataset kind '" + kind + "' (simulated, real, emulated, files)");
  }
  d.imus = read_imus(r, n["imus"]);
  return d;
}

std::string grid_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

/// `grid: {KEY: [v1, v2, ...]}` or `grid: {KEY: {from: a, to: b, count: n, scale: linear|log}}`:
/// the values of one parameter, as written (field unit), in order.
std::pair<std::string, std::vector<std::string>> read_grid(const Reader& r, const YAML::Node& g) {
  if (!g.IsMap() || g.size() != 1)
    r.fail(g, "grid must map one parameter to its values: {KEY: [v1, v2]} or {KEY: {from, to, count, scale}}");
  const auto& kv = *g.begin();
  const auto key = r.as<std::string>(kv.first, "grid: a parameter name");
  std::vector<std::string> values;
  const auto& v = kv.second;
  if (v.IsSequence()) {
    for (const auto& x : v) values.push_back(r.as<std::string>(x, "grid value"));
  } else if (v.IsMap()) {
    r.keys(v, "a grid range", {"from", "to", "count", "scale"});
    if (!v["from"] || !v["to"] || !v["count"]) r.fail(v, "a grid range needs from, to and count");
    const double from = r.as<double>(v["from"], "grid from"), to = r.as<double>(v["to"], "grid to");
    const auto count = r.as<long long>(v["count"], "grid count");
    if (count < 2 || count > 10000) r.fail(v["count"], "grid count must lie in 2 .. 10000");
    const std::string scale = v["scale"] ? r.as<std::string>(v["scale"], "grid scale") : "linear";
    if (scale != "linear" && scale != "log") r.fail(v["scale"], "grid scale is linear or log, got " + scale);
    if (scale == "log" && !(from > 0.0 && to > 0.0)) r.fail(v, "a log grid needs from and to above 0");
    for (long long i = 0; i < count; ++i) {
      const double f = static_cast<double>(i) / static_cast<double>(count - 1);
      values.push_back(grid_number(scale == "log" ? from * std::pow(to / from, f) : from + (to - from) * f));
    }
  } else {
    r.fail(v, "grid values are a list or {from, to, count, scale}");
  }
  if (values.empty()) r.fail(v, "grid needs at least one value");
  return {key, values};
}

/// `best_by: armse_2d  # m`: a metric of reports::grid_metrics, its unit comment checked.
std::string read_best_by(const Reader& r, const YAML::Node& n) {
  const auto name = r.as<std::string>(n, "best_by");
  const auto metrics = reports::grid_metrics();
  const auto it = std::find_if(metrics.begin(), metrics.end(), [&](const auto& m) { return m.name == name; });
  if (it == metrics.end()) {
    std::string known;
    for (const auto& m : metrics) known += (known.empty() ? "" : ", ") + m.name;
    r.fail(n, "unknown best_by metric '" + name + "' (" + known + ")");
  }
  if (const auto unit = r.unit_comment(n); !unit.empty() && unit != it->unit)
    r.fail(n, "best_by " + name + " is in " + it->unit + ", but the comment says " + unit);
  return name;
}

std::vector<AlgorithmSpec> read_algorithm(const Reader& r, const YAML::Node& n) {
  r.keys(n, "an algorithm entry", {"label", "id", "parameters", "grid", "best_by"});
  AlgorithmSpec a;
  a.line = Reader::line_of(n);
  if (!n["id"]) r.fail(n, "an algorithm entry needs an id");
  a.id = r.as<std::string>(n["id"], "id");
  a.label = n["label"] ? r.as<std::string>(n["label"], "label") : a.id;
  if (a.label.empty() || a.label.find_first_of(",\"\n@") != std::string::npos)
    r.fail(n["label"] ? n["label"] : n, "label '" + a.label + "' must be non-empty, without , \" @ or newlines");
  std::unique_ptr<engine::Algorithm> alg;
  try {
    alg = make_algorithm_or_throw(a.id);
  } catch (const std::invalid_argument& e) {
    r.fail(n["id"], e.what());
  }
  if (const auto& p = n["parameters"]) {
    if (!p.IsMap()) r.fail(p, "parameters must be a map of key: value # unit");
    const auto infos = alg->parameters();
    for (const auto& kv : p) {
      const auto key = r.as<std::string>(kv.first, "a parameter name");
      if (!kv.second.IsScalar()) r.fail(kv.second, "parameter " + key + " needs one value");
      const auto value = kv.second.Scalar();
      try {
        set_field_parameter(*alg, key, value);
      } catch (const std::invalid_argument& e) {
        r.fail(kv.first, e.what());
      }
      // A unit written beside the value must be the parameter's field unit: a config saying
      // "# deg/s" for a rad/s parameter would otherwise be silently 57 times off.
      const auto unit = r.unit_comment(kv.second);
      const auto info = std::find_if(infos.begin(), infos.end(), [&](const auto& i) { return i.key == key; });
      if (!unit.empty() && info != infos.end() && unit != info->unit &&
          std::find(info->other_units.begin(), info->other_units.end(), unit) == info->other_units.end())
        r.fail(kv.second, "parameter " + key + " is given in " + info->unit + ", but the comment says " + unit);
      a.parameters.emplace_back(key, value);
    }
  }
  if (!n["grid"]) {
    if (n["best_by"]) r.fail(n["best_by"], "best_by chooses the best value of a grid: this entry has no grid");
    return {a};
  }
  const std::string best_by = n["best_by"] ? read_best_by(r, n["best_by"]) : reports::kDefaultGridMetric;
  const auto [key, values] = read_grid(r, n["grid"]);
  // First the entry at its own setting, without the grid key: the figure fixed before the data
  // (protocol (i) of reports/armse_tables.hpp grid_best_markdown).
  AlgorithmSpec at_default = a;
  at_default.label = a.label + "[" + reports::kGridDefaultValue + "]";
  at_default.grid_base = a.label;
  at_default.grid_value = reports::kGridDefaultValue;
  at_default.best_by = best_by;
  std::vector<AlgorithmSpec> out{at_default};
  for (const auto& value : values) {
    AlgorithmSpec g = a;
    try {
      set_field_parameter(*alg->clone(), key, value);
    } catch (const std::invalid_argument& e) {
      r.fail(n["grid"], e.what());
    }
    g.parameters.emplace_back(key, value);
    g.label = a.label + "[" + key + "=" + value + "]";
    g.grid_base = a.label;
    g.grid_value = value;
    g.best_by = best_by;
    out.push_back(std::move(g));
  }
  return out;
}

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
