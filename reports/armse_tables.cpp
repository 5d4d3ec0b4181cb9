#include "reports/armse_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "reports/tables.hpp"
#include "stats/descriptive.hpp"

namespace pdr::reports {

namespace {

std::string mm(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 1000.0 * x);
  return buf;
}

/// Mean and median in mm of the finite values ("-" when none): describe() refuses NaN.
std::string mean_median(const std::vector<double>& v) {
  std::vector<double> kept;
  for (const double x : v)
    if (std::isfinite(x)) kept.push_back(x);
  if (kept.empty()) return "- | -";
  const auto d = stats::describe(kept);
  return mm(d.mean) + " | " + mm(d.median);
}

bool finite(const std::optional<double>& x) { return x && std::isfinite(*x); }

}  // namespace

std::string armse_table_markdown(const SweepResults& r) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const WalkRecord*>> by_label;
  for (const auto& w : r.walks) {
    if (!w.armse_2d_m && w.ok()) continue;
    if (!by_label.count(w.algorithm)) order.push_back(w.algorithm);
    by_label[w.algorithm].push_back(&w);
  }
  bool any = false;
  for (const auto& w : r.walks) any = any || w.armse_2d_m.has_value();
  if (!any) return {};
  std::string s =
      "## ARMSE against the trajectory truth (PyShoe's metric)\n\n"
      "ARMSE as PyShoe computes it (heading aligned where the estimate is first 0.8 m from its start; "
      "mean over samples of the per-sample RMS over 2 or 3 axes), in mm. *stored* is the figure the recording "
      "itself stores for the run's detector (PyShoe's `trial_error`: 2-D, rounded to mm, computed by its authors "
      "with code or data that differ from what is published, so not reproducible; its AMVD slot repeats ARED's). "
      "*failed*: runs that failed or gave no finite ARMSE (PyShoe's alignment undefined).\n\n"
      "| algorithm | detector | runs | failed | ARMSE 2D mean | median | ARMSE 3D mean | median | stored 2D mean | "
      "median |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& label : order) {
    std::vector<double> a2, a3, stored;
    std::size_t failed = 0;
    std::string detector;
    for (const auto* w : by_label[label]) {
      if (!w->ok() || !finite(w->armse_2d_m) || !finite(w->armse_3d_m)) {  // no figure: counted, not averaged
        ++failed;
        continue;
      }
      detector = w->detector;
      a2.push_back(*w->armse_2d_m);
      a3.push_back(*w->armse_3d_m);
      if (w->stored_armse_2d_m) stored.push_back(*w->stored_armse_2d_m);
    }
    s += "| " + label + " | " + (detector.empty() ? "-" : detector) + " | " + std::to_string(by_label[label].size()) +
         " | " + std::to_string(failed) + " | " + mean_median(a2) + " | " + mean_median(a3) + " | " +
         mean_median(stored) + " |\n";
  }
  return s;
}

std::vector<GridMetric> grid_metrics() {
  std::vector<GridMetric> out;
  for (const char* kind : {"trajectory", "footsteps", "closed_loop", "length"})
    for (const auto& key : field_metrics(kind)) {
      const bool metres = key.size() > 2 && key.compare(key.size() - 2, 2, "_m") == 0;
      out.push_back({metres ? key.substr(0, key.size() - 2) : key, metres ? "m" : "1"});
    }
  return out;
}

std::optional<double> grid_metric_value(const WalkRecord& w, const std::string& metric) {
  if (!w.ok()) return std::nullopt;
  std::optional<double> v;
  if (metric == "armse_2d")
    v = w.armse_2d_m;  // also without a catalog truth (listed files)
  else if (metric == "armse_3d")
    v = w.armse_3d_m;
  else if (metric == "EP")
    v = metric_of(w, Metric::kEP);
  else if (metric == "abs_ED")
    v = metric_of(w, Metric::kAbsED);
  else
    v = w.truth_value(metric + "_m");
  return finite(v) ? v : std::nullopt;
}

int choose_grid_value(const std::vector<std::vector<double>>& figures, const std::vector<std::size_t>& on) {
  int chosen = -1;
  double chosen_sum = 0.0;
  if (on.empty()) return chosen;
  for (std::size_t v = 0; v < figures.size(); ++v) {
    double sum = 0.0;
    bool complete = true;
    for (const std::size_t k : on) {
      complete = complete && std::isfinite(figures[v][k]);
      sum += figures[v][k];
    }
    if (complete && (chosen < 0 || sum <= chosen_sum)) {  // ties: the later value
      chosen = static_cast<int>(v);
      chosen_sum = sum;
    }
  }
  return chosen;
}

std::string grid_best_markdown(const SweepResults& r) {
  const auto metric_of = [&](const std::string& base) {
    const auto it = r.grid_best_by.find(base);
    return it != r.grid_best_by.end() ? it->second : std::string(kDefaultGridMetric);
  };
  const auto is_metres = [](const std::string& metric) { return metric != "EP" && metric != "abs_ED"; };
  const auto text = [&](const std::string& metric, double x) {  // metres shown in mm
    char buf[32];
    std::snprintf(buf, sizeof buf, is_metres(metric) ? "%.3f mm" : "%.6f", is_metres(metric) ? 1000.0 * x : x);
    return std::string(buf);
  };
  const auto mean_median_of = [&](const std::string& metric, const std::vector<double>& v) {
    if (v.empty()) return std::string("- | -");
    const auto d = stats::describe(v);
    return text(metric, d.mean) + " | " + text(metric, d.median);
  };
  struct Best {
    std::string value;
    double figure = 0.0;
  };
  struct Value {  // one grid value of one entry
    std::string value;
  };
  std::vector<std::pair<std::string, std::string>> order;  // (grid base, walk)
  std::map<std::pair<std::string, std::string>, Best> best;
  std::vector<std::string> entries, ids;             // in the order met
  std::map<std::string, std::string> id_of;          // grid base -> algorithm id
  std::map<std::string, std::vector<Value>> values;  // grid base -> its values, as listed
  struct Grid {  // one entry's figures: recordings in the order met, with their dataset
    std::vector<std::string> recordings, dataset;
    std::map<std::pair<std::string, std::string>, double> figure;  // (value, recording) -> figure
    std::map<std::string, double> default_figure;                  // recording -> figure at the default
  };
  std::map<std::string, Grid> grids;
  for (const auto& w : r.walks) {  // job order: within a recording, grid values in the order listed
    if (w.grid_base.empty()) continue;
    auto& g = grids[w.grid_base];
    const std::string rec = w.walk_id.empty() ? w.walk : w.walk_id;
    if (w.grid_value == kGridDefaultValue) {
      if (const auto f = grid_metric_value(w, metric_of(w.grid_base))) g.default_figure[rec] = *f;
      continue;
    }
    if (!id_of.count(w.grid_base)) {
      entries.push_back(w.grid_base);
      id_of[w.grid_base] = w.algorithm_id;
      if (std::find(ids.begin(), ids.end(), w.algorithm_id) == ids.end()) ids.push_back(w.algorithm_id);
    }
    auto& vs = values[w.grid_base];
    auto v = std::find_if(vs.begin(), vs.end(), [&](const Value& x) { return x.value == w.grid_value; });
    if (v == vs.end()) v = vs.insert(vs.end(), Value{w.grid_value});
    const auto figure = grid_metric_value(w, metric_of(w.grid_base));
    if (!figure) continue;
    g.figure[{w.grid_value, rec}] = *figure;
    if (std::find(g.recordings.begin(), g.recordings.end(), rec) == g.recordings.end()) {  // recordings with a figure
      g.recordings.push_back(rec);
      g.dataset.push_back(w.dataset);
    }
    const auto key = std::make_pair(w.grid_base, w.walk);
    auto [it, fresh] = best.try_emplace(key, Best{w.grid_value, *figure});
    if (fresh) {
      order.push_back(key);
    } else if (*figure <= it->second.figure) {
      it->second = {w.grid_value, *figure};  // ties: the later value
    }
  }
  if (order.empty()) return {};
  std::string s =
      "## Threshold search: the best grid value per recording\n\n"
      "Per entry and recording, the grid value with the smallest unrounded figure named by the entry's "
      "`best_by` (metres shown in mm); exact ties go to the later grid value. PyShoe's own search compares "
      "2-D ARMSE rounded to mm, ties to the later value.\n\n"
      "| entry | recording | best value | best_by | figure |\n|---|---|---:|---|---:|\n";
  for (const auto& key : order) {
    const auto& b = best[key];
    const auto metric = metric_of(key.first);
    s += "| " + key.first + " | " + key.second + " | " + b.value + " | " + metric + " | " + text(metric, b.figure) +
         " |\n";
  }
  // The four protocols per entry; per algorithm id and best_by, also the oracle over its
  // entries per recording (over detectors, as PyShoe's stored best_error is).
  s += "\n## Protocols: the figure at the setting each way of choosing it gives\n\n"
       "Every figure is a mean over the entry's recordings of its `best_by` figure (metres in mm). "
       "(i) *default*: the entry's own setting, fixed before the data; (ii) *best single*: the one grid value "
       "with the smallest mean on all recordings (chosen on the scored data); (iii) *leave one recording out*: "
       "each recording scored at the value chosen as (ii) on the other recordings, and *leave one dataset out*: "
       "each dataset's recordings scored at the value chosen on the other datasets (\"-\": one dataset); "
       "(iv) *oracle*: the best value per recording (tuned on each scored recording). \"(k failed)\": recordings "
       "without a figure at the chosen value, left out of that mean.\n\n"
       "| entry | best_by | recordings | (i) default: mean | (ii) best single: value | (ii) mean | "
       "(iii) leave one recording out: mean | (iii) leave one dataset out: mean | (iv) oracle: mean | (iv) median |\n"
       "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>>
      best_of_id;  // (id, metric) -> walk -> min
  std::vector<std::pair<std::string, std::string>> id_metrics;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& e : entries) {
    const auto metric = metric_of(e);
    const auto& g = grids[e];
    const std::size_t n = g.recordings.size();
    std::vector<std::vector<double>> figures;
    for (const auto& v : values[e]) {
      std::vector<double> row(n, nan);
      for (std::size_t k = 0; k < n; ++k)
        if (const auto it = g.figure.find({v.value, g.recordings[k]}); it != g.figure.end()) row[k] = it->second;
      figures.push_back(std::move(row));
    }
    const auto scored = [&](const std::vector<double>& f) {  // "mean (k failed)" over the recordings
      std::vector<double> kept;
      for (const double x : f)
        if (std::isfinite(x)) kept.push_back(x);
      if (kept.empty()) return std::string("-");
      std::string out = text(metric, stats::describe(kept).mean);
      if (kept.size() < f.size()) out += " (" + std::to_string(f.size() - kept.size()) + " failed)";
      return out;
    };
    std::vector<std::size_t> all(n);
    for (std::size_t k = 0; k < n; ++k) all[k] = k;
    std::vector<double> at_default(n, nan), loo(n, nan), lodo(n, nan);
    for (std::size_t k = 0; k < n; ++k)
      if (const auto it = g.default_figure.find(g.recordings[k]); it != g.default_figure.end())
        at_default[k] = it->second;
    const int single = choose_grid_value(figures, all);
    for (std::size_t k = 0; k < n; ++k) {
      std::vector<std::size_t> others;
      for (std::size_t j = 0; j < n; ++j)
        if (j != k) others.push_back(j);
      if (const int v = choose_grid_value(figures, others); v >= 0) loo[k] = figures[static_cast<std::size_t>(v)][k];
    }
    std::vector<std::string> sets;
    for (const auto& d : g.dataset)
      if (std::find(sets.begin(), sets.end(), d) == sets.end()) sets.push_back(d);
    for (const auto& d : sets) {
      std::vector<std::size_t> others;
      for (std::size_t j = 0; j < n; ++j)
        if (g.dataset[j] != d) others.push_back(j);
      const int v = choose_grid_value(figures, others);
      for (std::size_t k = 0; k < n; ++k)
        if (g.dataset[k] == d && v >= 0) lodo[k] = figures[static_cast<std::size_t>(v)][k];
    }
    const auto id_metric = std::make_pair(id_of[e], metric);
    if (std::find(id_metrics.begin(), id_metrics.end(), id_metric) == id_metrics.end()) id_metrics.push_back(id_metric);
    std::vector<double> per;
    for (const auto& key : order)
      if (key.first == e) {
        const double f = best[key].figure;
        per.push_back(f);
        auto [it, fresh] = best_of_id[id_metric].try_emplace(key.second, f);
        if (!fresh) it->second = std::min(it->second, f);
      }
    s += "| " + e + " | " + metric + " | " + std::to_string(n) + " | " +
         (g.default_figure.empty() ? "-" : scored(at_default)) + " | " +
         (single >= 0 ? values[e][static_cast<std::size_t>(single)].value : "-") + " | " +
         (single >= 0 ? scored(figures[static_cast<std::size_t>(single)]) : "-") + " | " + (n > 1 ? scored(loo) : "-") +
         " | " + (sets.size() > 1 ? scored(lodo) : "-") + " | " + mean_median_of(metric, per) + " |\n";
  }
  for (const auto& [id, metric] : id_metrics) {
    std::vector<double> per;
    for (const auto& [walk, f] : best_of_id[{id, metric}]) per.push_back(f);
    s += "| " + id + ", best entry per recording | " + metric + " | " + std::to_string(per.size()) + " | | | | | | " +
         mean_median_of(metric, per) + " |\n";
  }
  return s;
}

}  // namespace pdr::reports
