#include "reports/results_json.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace pdr::reports {

using nlohmann::json;

namespace {

json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
json opt_number(const std::optional<double>& x) { return x ? number(*x) : json(nullptr); }

json cell_ref(const SweepResults& r, std::size_t i) {
  return {{"algorithm", r.cells[i].algorithm}, {"config", r.cells[i].config}};
}

json walk_json(const WalkRecord& w) {
  json truth = {{"kind", w.truth_kind.empty() ? json(nullptr) : json(w.truth_kind)}};
  for (const auto& [k, v] : w.truth) truth[k] = number(v);
  return {{"job", w.job},
          {"walk_id", w.walk_id},
          {"ground_truth", truth},
          {"algorithm", w.algorithm},
          {"algorithm_id", w.algorithm_id},
          {"config", w.config},
          {"walk", w.walk},
          {"dataset", w.dataset},
          {"imu", w.imu},
          {"samples", w.samples},
          {"true_length_m", opt_number(w.true_length_m)},
          {"EP", opt_number(w.EP)},
          {"ED", opt_number(w.ED)},
          {"distance_m", number(w.distance_m)},
          {"displacement_m", number(w.displacement_m)},
          {"stationary_fraction", number(w.stationary_fraction)},
          {"clipped", {{"accel_samples", w.clipped_accel}, {"gyro_samples", w.clipped_gyro}}},
          {"failure", w.failure.empty() ? json(nullptr) : json(w.failure)},
          {"armse_2d_m", opt_number(w.armse_2d_m)},
          {"armse_3d_m", opt_number(w.armse_3d_m)},
          {"detector", w.detector},
          {"stored_armse_2d_m", opt_number(w.stored_armse_2d_m)},
          {"grid_base", w.grid_base},
          {"grid_value", w.grid_value}};
}

std::optional<double> get_optional(const json& w, const char* key) {
  if (!w.contains(key) || !w[key].is_number()) return std::nullopt;  // older results: absent
  return w[key].get<double>();
}
std::string get_text(const json& w, const char* key) {
  return w.contains(key) && w[key].is_string() ? w[key].get<std::string>() : std::string();
}

json metric_json(const MetricStats& m) {
  json j = {{"n_valid", m.n_valid}, {"n", m.kept.size()}};
  json removed = json::array();
  for (std::size_t i = 0; i < m.removed_walks.size(); ++i)
    removed.push_back({{"walk", m.removed_walks[i]}, {"value", number(m.removed_values[i])}});
  j["removed_outliers"] = removed;
  if (m.summary) {
    const auto& s = *m.summary;
    j["mean"] = number(s.mean);
    j["sd"] = number(s.sd);
    j["median"] = number(s.median);
    j["q1"] = number(s.q1);
    j["q3"] = number(s.q3);
    j["iqr"] = number(s.iqr);
    j["min"] = number(s.min);
    j["max"] = number(s.max);
  }
  j["shapiro_wilk"] =
      m.sw_W ? json{{"W", number(*m.sw_W)}, {"p", opt_number(m.sw_p)}} : json{{"not_computed", m.sw_note}};
  return j;
}

json test_json(const SweepResults& r, const PairTest& t) {
  json j = {{"metric", metric_key(t.metric)}, {"a", cell_ref(r, t.a)}, {"b", cell_ref(r, t.b)}};
  if (t.welch) {
    const auto& w = *t.welch;
    j["welch"] = {{"t", number(w.t)},
                  {"df", number(w.df)},
                  {"p", number(w.p)},
                  {"mean_a", number(w.mean_a)},
                  {"mean_b", number(w.mean_b)},
                  {"n_a", w.n_a},
                  {"n_b", w.n_b},
                  {"ci_low", number(w.ci_low)},
                  {"ci_high", number(w.ci_high)},
                  {"conf_level", w.conf_level}};
  } else {
    j["welch"] = {{"not_computed", t.note}};
  }
  if (t.p_holm) j["p_holm"] = number(*t.p_holm);
  return j;
}

template <class T>
T get(const json& j, const char* key, const std::string& name) {
  if (!j.is_object() || !j.contains(key)) throw std::invalid_argument(name + ": missing field '" + key + "'");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception& e) {
    throw std::invalid_argument(name + ": field '" + key + "': " + e.what());
  }
}
const json& field(const json& j, const char* key, const std::string& name) {
  if (!j.is_object() || !j.contains(key)) throw std::invalid_argument(name + ": missing field '" + key + "'");
  return j.at(key);
}
double get_number(const json& j, const char* key, const std::string& name) {
  if (j.is_object() && j.contains(key) && j.at(key).is_null()) return std::nan("");
  return get<double>(j, key, name);
}

}  // namespace

std::string results_to_json(const SweepResults& r) {
  const auto& p = r.provenance;
  json j;
  j["schema_version"] = kSchemaVersion;
  j["provenance"] = {{"version", p.version},
                     {"git_revision", p.git_revision},
                     {"config_path", p.config_path},
                     {"config_name", p.config_name},
                     {"config_hash", p.config_hash},
                     {"command_line", p.command_line},
                     {"datasets", p.datasets},
                     {"seeds", p.seeds},
                     {"threads", p.threads},
                     {"shard", p.shard},
                     {"total_jobs", p.total_jobs},
                     {"settings_not_applied", p.settings_not_applied},
                     {"timings_s", {{"load", p.seconds_load}, {"run", p.seconds_run}, {"stats", p.seconds_stats}}}};
  json algs = json::array();
  for (const auto& a : r.algorithms) {
    json params = json::object();
    for (const auto& [k, v] : a.parameters) params[k] = v;
    algs.push_back({{"label", a.label}, {"id", a.id}, {"parameters", params}});
  }
  j["algorithms"] = algs;
  if (!r.grid_best_by.empty()) j["grid_best_by"] = r.grid_best_by;
  j["configurations"] = r.configurations;
  const auto& s = r.statistics;
  json pairs = json::array();
  for (const auto& [a, b] : s.comparison_pairs) pairs.push_back({{"a", a}, {"b", b}});
  j["statistics_options"] = {{"outliers", {{"rule", s.outlier_rule}, {"k", s.outlier_k}}},
                             {"alpha", s.alpha},
                             {"comparison_sets", s.comparison_sets},
                             {"comparison_pairs", pairs},
                             {"all_pairs", s.all_pairs},
                             {"welch_tables", s.welch_tables ? json(*s.welch_tables) : json(nullptr)}};
  if (!p.shard.empty())  // a shard's walks alone: no statistics of partial data
    j["partial"] = {{"shard", p.shard},
                    {"note", "the walks of one shard, no statistics: pdrbench merge combines all shards"},
                    {"figures", r.figures}};
  j["failed_walks"] = r.failed();
  json walks = json::array();
  for (const auto& w : r.walks) walks.push_back(walk_json(w));
  j["walks"] = std::move(walks);
  if (p.shard.empty()) {  // statistics only of the whole sweep
    json cells = json::array();
    for (const auto& c : r.cells) {
      json cj = {{"algorithm", c.algorithm}, {"config", c.config}, {"n_walks", c.n_walks}, {"n_failed", c.n_failed}};
      for (Metric m : kMetrics) cj[metric_key(m)] = metric_json(c.of(m));
      cells.push_back(std::move(cj));
    }
    j["cells"] = std::move(cells);
    json all = json::array(), named = json::array();
    for (const auto& t : r.all_pairs) all.push_back(test_json(r, t));
    for (const auto& t : r.comparisons) named.push_back(test_json(r, t));
    j["welch_all_pairs"] = std::move(all);
    j["comparisons"] = std::move(named);
  }
  json catalog_ds = json::array();
  for (const auto& d : r.catalog_datasets) {
    json pub = json::array();
    for (const auto& f : d.published) {
      json per_file = json::object();
      for (const auto& [file, v] : f.per_file) per_file[file] = v;
      pub.push_back({{"metric", f.metric},
                     {"value", opt_number(f.value)},
                     {"per_file", per_file},
                     {"method", f.method},
                     {"source", f.source}});
    }
    catalog_ds.push_back({{"name", d.name},
                          {"title", d.title},
                          {"citation", d.citation},
                          {"origin", d.origin},
                          {"truth_kind", d.truth_kind},
                          {"published", pub}});
  }
  j["field_datasets"] = std::move(catalog_ds);  // the schema's key (kept: older results read alike)
  return j.dump(1) + "\n";
}

SweepResults results_from_json(const std::string& text, const std::string& name) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(name + ": not JSON: " + e.what());
  }
  const int version = get<int>(j, "schema_version", name);
  if (version != kSchemaVersion)
    throw std::invalid_argument(name + ": schema_version " + std::to_string(version) + ", this pdrbench reads " +
                                std::to_string(kSchemaVersion));
  SweepResults r;
  const json& p = j.at("provenance");
  auto& pv = r.provenance;
  pv.version = get<std::string>(p, "version", name);
  pv.git_revision = get<std::string>(p, "git_revision", name);
  pv.config_path = get<std::string>(p, "config_path", name);
  pv.config_name = get<std::string>(p, "config_name", name);
  pv.config_hash = get<std::string>(p, "config_hash", name);
  pv.command_line = get<std::string>(p, "command_line", name);
  pv.datasets = get<std::vector<std::string>>(p, "datasets", name);
  pv.seeds = get<std::vector<std::uint64_t>>(p, "seeds", name);
  pv.shard = get<std::string>(p, "shard", name);
  pv.total_jobs = get<std::size_t>(p, "total_jobs", name);
  if (p.contains("settings_not_applied"))  // older results: absent
    pv.settings_not_applied = get<std::vector<std::string>>(p, "settings_not_applied", name);
  if (j.contains("partial")) r.figures = get<bool>(field(j, "partial", name), "figures", name);
  for (const auto& a : field(j, "algorithms", name)) {
    AlgorithmEntry e{get<std::string>(a, "label", name), get<std::string>(a, "id", name), {}};
    for (const auto& [k, v] : field(a, "parameters", name).items()) e.parameters.emplace_back(k, v.get<std::string>());
    r.algorithms.push_back(std::move(e));
  }
  r.configurations = get<std::vector<std::string>>(j, "configurations", name);
  if (j.contains("grid_best_by"))  // older results: absent
    for (const auto& [base, metric] : j.at("grid_best_by").items()) r.grid_best_by[base] = metric.get<std::string>();
  const json& so = field(j, "statistics_options", name);
  const json& out = field(so, "outliers", name);
  r.statistics.outlier_rule = get<std::string>(out, "rule", name);
  r.statistics.outlier_k = get<double>(out, "k", name);
  r.statistics.alpha = get<double>(so, "alpha", name);
  r.statistics.comparison_sets = get<std::vector<std::string>>(so, "comparison_sets", name);
  r.statistics.all_pairs = !so.contains("all_pairs") || so["all_pairs"].get<bool>();  // older results: on
  if (so.contains("welch_tables") && !so["welch_tables"].is_null())
    r.statistics.welch_tables = so["welch_tables"].get<bool>();
  for (const auto& c : field(so, "comparison_pairs", name))
    r.statistics.comparison_pairs.emplace_back(get<std::string>(c, "a", name), get<std::string>(c, "b", name));
  for (const auto& w : field(j, "walks", name)) {
    WalkRecord x;
    x.job = get<std::size_t>(w, "job", name);
    x.algorithm = get<std::string>(w, "algorithm", name);
    x.algorithm_id = get<std::string>(w, "algorithm_id", name);
    x.config = get<std::string>(w, "config", name);
    x.walk = get<std::string>(w, "walk", name);
    x.dataset = get<std::string>(w, "dataset", name);
    x.imu = get<int>(w, "imu", name);
    x.samples = get<std::size_t>(w, "samples", name);
    const auto known = [](double v) { return std::isnan(v) ? std::nullopt : std::optional(v); };  // null: no length
    x.true_length_m = known(get_number(w, "true_length_m", name));
    x.EP = known(get_number(w, "EP", name));
    x.ED = known(get_number(w, "ED", name));
    x.distance_m = get_number(w, "distance_m", name);
    x.displacement_m = get_number(w, "displacement_m", name);
    x.stationary_fraction = get_number(w, "stationary_fraction", name);
    const json& c = field(w, "clipped", name);
    x.clipped_accel = get<std::size_t>(c, "accel_samples", name);
    x.clipped_gyro = get<std::size_t>(c, "gyro_samples", name);
    const json& f = field(w, "failure", name);
    x.failure = f.is_null() ? std::string() : f.get<std::string>();
    x.walk_id = w.contains("walk_id") ? get<std::string>(w, "walk_id", name) : x.dataset + "/" + x.walk;
    if (w.contains("ground_truth")) {
      for (const auto& [k, v] : w.at("ground_truth").items()) {
        if (k == "kind")
          x.truth_kind = v.is_null() ? "" : v.get<std::string>();
        else
          x.truth.emplace_back(k, v.is_null() ? std::nan("") : v.get<double>());
      }
    }
    x.armse_2d_m = get_optional(w, "armse_2d_m");
    x.armse_3d_m = get_optional(w, "armse_3d_m");
    x.detector = get_text(w, "detector");
    x.stored_armse_2d_m = get_optional(w, "stored_armse_2d_m");
    x.grid_base = get_text(w, "grid_base");
    x.grid_value = get_text(w, "grid_value");
    r.walks.push_back(std::move(x));
  }
  if (j.contains("field_datasets"))
    for (const auto& d : j.at("field_datasets")) {
      CatalogDataset fd{get<std::string>(d, "name", name),       get<std::string>(d, "title", name),
                        get<std::string>(d, "citation", name),   get<std::string>(d, "origin", name),
                        get<std::string>(d, "truth_kind", name), {}};
      for (const auto& f : field(d, "published", name)) {
        PublishedFigure pf;
        pf.metric = get<std::string>(f, "metric", name);
        if (!f.at("value").is_null()) pf.value = f.at("value").get<double>();
        for (const auto& [file, v] : field(f, "per_file", name).items())
          pf.per_file.emplace_back(file, v.get<double>());
        pf.method = get<std::string>(f, "method", name);
        pf.source = get<std::string>(f, "source", name);
        fd.published.push_back(std::move(pf));
      }
      r.catalog_datasets.push_back(std::move(fd));
    }
  return r;
}

std::string trajectories_to_json(const SweepResults& r) {
  json j = json::object();
  for (const auto& w : r.walks) {
    json pts = json::array();
    for (const auto& p : w.trajectory) pts.push_back({p[0], p[1]});
    j[std::to_string(w.job)] = std::move(pts);
  }
  return j.dump() + "\n";
}

void trajectories_from_json(const std::string& text, const std::string& name, SweepResults& r) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(name + ": not JSON: " + e.what());
  }
  for (auto& w : r.walks) {
    const auto key = std::to_string(w.job);
    if (!j.contains(key)) continue;
    w.trajectory.clear();
    for (const auto& p : j.at(key)) w.trajectory.push_back({p.at(0).get<float>(), p.at(1).get<float>()});
  }
}

}  // namespace pdr::reports
