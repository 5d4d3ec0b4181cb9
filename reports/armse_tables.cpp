#include "reports/armse_tables.hpp"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>

#include "stats/descriptive.hpp"

namespace pdr::reports {

namespace {

std::string mm(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", 1000.0 * x);
  return buf;
}

std::string mean_median(const std::vector<double>& v) {
  if (v.empty()) return "- | -";
  const auto d = stats::describe(v);
  return mm(d.mean) + " | " + mm(d.median);
}

/// numpy's round(x, 3), PyShoe's reported figure (as engine/pyshoe_metrics round_mm).
double round_mm(double x) { return std::nearbyint(x * 1000.0) / 1000.0; }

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
      "with code or data that differ from what is published, so not reproducible; its AMVD slot repeats ARED's).\n\n"
      "| algorithm | detector | runs | failed | ARMSE 2D mean | median | ARMSE 3D mean | median | stored 2D mean | median |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& label : order) {
    std::vector<double> a2, a3, stored;
    std::size_t failed = 0;
    std::string detector;
    for (const auto* w : by_label[label]) {
      if (!w->ok() || !w->armse_2d_m) {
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

std::string grid_best_markdown(const SweepResults& r) {
  struct Best {
    std::string value;
    double rounded = 0.0;
    bool set = false;
  };
  struct Value {  // one grid value of one entry, over the recordings
    std::string value;
    double sum = 0.0;
    std::size_t ok = 0;
  };
  std::vector<std::pair<std::string, std::string>> order;  // (grid base, walk)
  std::map<std::pair<std::string, std::string>, Best> best;
  std::vector<std::string> entries, ids;                     // in the order met
  std::map<std::string, std::string> id_of;                  // grid base -> algorithm id
  std::map<std::string, std::vector<Value>> values;          // grid base -> its values, as listed
  std::map<std::string, std::size_t> recordings;             // grid base -> recordings it ran on
  for (const auto& w : r.walks) {  // job order: within a recording, grid values in the order listed
    if (w.grid_base.empty()) continue;
    if (!id_of.count(w.grid_base)) {
      entries.push_back(w.grid_base);
      id_of[w.grid_base] = w.algorithm_id;
      if (std::find(ids.begin(), ids.end(), w.algorithm_id) == ids.end()) ids.push_back(w.algorithm_id);
    }
    auto& vs = values[w.grid_base];
    auto v = std::find_if(vs.begin(), vs.end(), [&](const Value& x) { return x.value == w.grid_value; });
    if (v == vs.end()) v = vs.insert(vs.end(), Value{w.grid_value});
    if (!w.ok() || !w.armse_2d_m) continue;
    v->sum += *w.armse_2d_m;
    ++v->ok;
    const auto key = std::make_pair(w.grid_base, w.walk);
    auto [it, fresh] = best.try_emplace(key);
    if (fresh) {
      order.push_back(key);
      ++recordings[w.grid_base];
    }
    const double e = round_mm(*w.armse_2d_m);
    if (!it->second.set || e <= it->second.rounded) it->second = {w.grid_value, e, true};  // ties: the later value
  }
  if (order.empty()) return {};
  std::string s = "## Threshold search: the best grid value per recording\n\n"
                  "Smallest 2-D ARMSE rounded to mm; ties go to the later grid value (PyShoe's rule).\n\n"
                  "| entry | recording | best value | ARMSE 2D [mm] |\n|---|---|---:|---:|\n";
  for (const auto& key : order) {
    const auto& b = best[key];
    s += "| " + key.first + " | " + key.second + " | " + b.value + " | " + mm(b.rounded) + " |\n";
  }
  // Two ways to tune: one value for every recording (the value with the smallest mean 2-D ARMSE
  // among those that ran on all of them; ties to the later value), or a value per recording (the
  // mean of the rounded per-recording bests, as PyShoe's stored best_error); per algorithm id,
  // also the best entry per recording (over detectors, as best_error is).
  s += "\n## Threshold search: one value for all recordings, or tuned per recording\n\n"
       "| entry | recordings | best single value | its ARMSE 2D mean [mm] | tuned per recording: mean | median |\n"
       "|---|---:|---:|---:|---:|---:|\n";
  std::map<std::string, std::map<std::string, double>> best_of_id;  // id -> walk -> min over entries
  for (const auto& e : entries) {
    const std::size_t n = recordings[e];
    const Value* single = nullptr;
    for (const auto& v : values[e])
      if (n > 0 && v.ok == n && (!single || v.sum <= single->sum)) single = &v;
    std::vector<double> per;
    for (const auto& key : order)
      if (key.first == e) {
        per.push_back(best[key].rounded);
        auto [it, fresh] = best_of_id[id_of[e]].try_emplace(key.second, best[key].rounded);
        if (!fresh) it->second = std::min(it->second, best[key].rounded);
      }
    s += "| " + e + " | " + std::to_string(n) + " | " + (single ? single->value : "-") + " | " +
         (single ? mm(single->sum / static_cast<double>(n)) : "-") + " | " + mean_median(per) + " |\n";
  }
  for (const auto& id : ids) {
    std::vector<double> per;
    for (const auto& [walk, e] : best_of_id[id]) per.push_back(e);
    s += "| " + id + ", best entry per recording | " + std::to_string(per.size()) + " | | | " + mean_median(per) + " |\n";
  }
  return s;
}

}  // namespace pdr::reports
