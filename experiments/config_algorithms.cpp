#include "experiments/config_algorithms.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "datasets/catalog/yaml_reader.hpp"
#include "experiments/algorithm_config.hpp"
#include "reports/armse_tables.hpp"

namespace pdr::experiments {

using Reader = YamlReader;

namespace {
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
}  // namespace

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

}  // namespace pdr::experiments
