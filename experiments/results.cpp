#include "experiments/results.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "stats/descriptive.hpp"
#include "stats/multiple_comparisons.hpp"
#include "stats/outliers.hpp"
#include "stats/shapiro_wilk.hpp"
#include "stats/t_tests.hpp"

namespace pdr::experiments {

using reports::Cell;
using reports::Metric;
using reports::MetricStats;
using reports::PairTest;
using reports::SweepResults;

namespace {

stats::OutlierSettings outlier_settings(const reports::StatisticsOptions& o) {
  stats::OutlierSettings s;
  s.k = o.outlier_k;
  s.rule = o.outlier_rule == "none"         ? stats::OutlierRule::kNone
           : o.outlier_rule == "median_mad" ? stats::OutlierRule::kMedianMad
                                            : stats::OutlierRule::kMeanSd;
  return s;
}

MetricStats metric_stats(const std::vector<const reports::WalkRecord*>& walks, Metric m,
                         const stats::OutlierSettings& outliers) {
  MetricStats s;
  std::vector<double> x;
  std::vector<const reports::WalkRecord*> ok;
  for (const auto* w : walks)
    if (const auto v = metric_of(*w, m); v && w->ok()) {  // a walk without a length has no EP/ED
      x.push_back(*v);
      ok.push_back(w);
    }
  s.n_valid = x.size();
  if (x.empty()) {
    s.sw_note = "no successful walks";
    return s;
  }
  const auto o = stats::remove_outliers(x, outliers);
  s.kept = o.kept;
  for (std::size_t i = 0; i < o.removed_index.size(); ++i) {
    s.removed_walks.push_back(ok[o.removed_index[i]]->walk);
    s.removed_values.push_back(o.removed_values[i]);
  }
  if (!s.kept.empty()) s.summary = stats::describe(s.kept);
  if (s.kept.size() < 3) {
    s.sw_note = "n = " + std::to_string(s.kept.size()) + ": Shapiro-Wilk needs 3 <= n <= 5000";
  } else {
    try {
      const auto sw = stats::shapiro_wilk(s.kept);
      s.sw_W = sw.W;
      s.sw_p = sw.p;
    } catch (const std::invalid_argument& e) {
      s.sw_note = e.what();
    }
  }
  return s;
}

PairTest pair_test(const SweepResults& r, std::size_t a, std::size_t b, Metric m) {
  PairTest t;
  t.a = a;
  t.b = b;
  t.metric = m;
  const auto& xa = r.cells[a].of(m).kept;
  const auto& xb = r.cells[b].of(m).kept;
  if (xa.size() < 2 || xb.size() < 2) {
    t.note = "needs at least 2 walks in each cell (n = " + std::to_string(xa.size()) + ", " +
             std::to_string(xb.size()) + ")";
    return t;
  }
  try {
    t.welch = stats::welch_t_test(xa, xb);
  } catch (const std::invalid_argument& e) {
    t.note = e.what();
  }
  return t;
}

/// The named comparisons as (cell a, cell b), without repeats, in a stable order.
std::vector<std::pair<std::size_t, std::size_t>> named_pairs(const SweepResults& r) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::set<std::pair<std::size_t, std::size_t>> seen;
  const auto add = [&](std::size_t a, std::size_t b) {
    if (a >= r.cells.size() || b >= r.cells.size() || a == b) return;
    if (seen.insert({std::min(a, b), std::max(a, b)}).second) out.emplace_back(a, b);
  };
  const auto& sets = r.statistics.comparison_sets;
  const bool by_alg = std::find(sets.begin(), sets.end(), "same_algorithm") != sets.end();
  const bool by_conf = std::find(sets.begin(), sets.end(), "same_configuration") != sets.end();
  for (std::size_t i = 0; i < r.cells.size(); ++i)
    for (std::size_t j = i + 1; j < r.cells.size(); ++j) {
      const auto& a = r.cells[i];
      const auto& b = r.cells[j];
      if ((by_alg && a.algorithm == b.algorithm) || (by_conf && a.config == b.config)) add(i, j);
    }
  for (const auto& [sa, sb] : r.statistics.comparison_pairs) {
    const auto split = [&](const std::string& s) {
      const auto at = s.rfind('@');
      return r.find_cell(s.substr(0, at), s.substr(at + 1));
    };
    add(split(sa), split(sb));
  }
  return out;
}

}  // namespace

void compute_statistics(SweepResults& r) {
  const auto outliers = outlier_settings(r.statistics);
  r.cells.clear();
  r.all_pairs.clear();
  r.comparisons.clear();
  for (const auto& alg : r.algorithms)
    for (const auto& conf : r.configurations) {
      Cell c;
      c.algorithm = alg.label;
      c.config = conf;
      std::vector<const reports::WalkRecord*> walks;
      for (const auto& w : r.walks)
        if (w.algorithm == alg.label && w.config == conf) walks.push_back(&w);
      c.n_walks = walks.size();
      for (const auto* w : walks)
        if (!w->ok()) ++c.n_failed;
      for (Metric m : reports::kMetrics) c.metric[reports::metric_index(m)] = metric_stats(walks, m, outliers);
      r.cells.push_back(std::move(c));
    }
  for (Metric m : reports::kMetrics)
    for (std::size_t i = 0; r.statistics.all_pairs && i < r.cells.size(); ++i)
      for (std::size_t j = i + 1; j < r.cells.size(); ++j) r.all_pairs.push_back(pair_test(r, i, j, m));
  const auto named = named_pairs(r);
  for (Metric m : reports::kMetrics) {
    const std::size_t first = r.comparisons.size();
    std::vector<double> p;
    for (const auto& [a, b] : named) {
      r.comparisons.push_back(pair_test(r, a, b, m));
      if (r.comparisons.back().welch) p.push_back(r.comparisons.back().welch->p);
    }
    const auto adjusted = stats::holm_adjust(p);
    std::size_t k = 0;
    for (std::size_t i = first; i < r.comparisons.size(); ++i)
      if (r.comparisons[i].welch) r.comparisons[i].p_holm = adjusted[k++];
  }
}

SweepResults merge_results(std::vector<SweepResults> parts) {
  if (parts.empty()) throw std::invalid_argument("merge needs at least one results folder");
  SweepResults out = std::move(parts.front());
  for (std::size_t i = 1; i < parts.size(); ++i) {
    auto& p = parts[i];
    if (p.provenance.config_hash != out.provenance.config_hash || p.provenance.total_jobs != out.provenance.total_jobs)
      throw std::invalid_argument("results to merge come from different sweeps (config hash " +
                                  out.provenance.config_hash + " vs " + p.provenance.config_hash + ")");
    for (auto& w : p.walks) out.walks.push_back(std::move(w));
  }
  std::sort(out.walks.begin(), out.walks.end(), [](const auto& a, const auto& b) { return a.job < b.job; });
  for (std::size_t i = 0; i < out.walks.size(); ++i) {
    if (out.walks[i].job != i)
      throw std::invalid_argument(out.walks[i].job < i ? "job " + std::to_string(out.walks[i].job) + " appears in two shards"
                                                       : "job " + std::to_string(i) + " is missing from the shards");
  }
  if (out.walks.size() != out.provenance.total_jobs)
    throw std::invalid_argument("the shards hold " + std::to_string(out.walks.size()) + " of " +
                                std::to_string(out.provenance.total_jobs) + " jobs");
  out.provenance.shard.clear();
  return out;
}

}  // namespace pdr::experiments
