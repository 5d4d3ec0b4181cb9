#include "experiments/sweep_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "experiments/runner.hpp"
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

namespace {
/// The shard checks of merge_results: every part a distinct shard K of one N, holding exactly
/// its slice of the jobs, and no shard missing.
void check_shards(const std::vector<SweepResults>& parts, const std::vector<std::string>& names) {
  const auto name = [&](std::size_t i) { return i < names.size() ? names[i] : "part " + std::to_string(i + 1); };
  std::vector<Shard> shards;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].provenance.shard.empty())
      throw std::invalid_argument(name(i) +
                                  ": not a shard's results (merge combines the outputs of `pdrbench run --shard K/N`)");
    shards.push_back(parse_shard(parts[i].provenance.shard));
  }
  const std::size_t n = shards.front().count;
  std::vector<std::string> seen(n);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const auto& s = shards[i];
    if (s.count != n)
      throw std::invalid_argument(name(i) + ": shard " + s.text() + " of another split than " + name(0) + " (" +
                                  shards.front().text() + ")");
    if (!seen[s.index].empty())
      throw std::invalid_argument("shard " + s.text() + " given twice: " + seen[s.index] + " and " + name(i));
    seen[s.index] = name(i);
    const auto [begin, end] = shard_range(parts[i].provenance.total_jobs, s);
    bool own = parts[i].walks.size() == end - begin;
    for (const auto& w : parts[i].walks) own = own && w.job >= begin && w.job < end;
    if (!own)
      throw std::invalid_argument(name(i) + ": shard " + s.text() + " should hold jobs " + std::to_string(begin) +
                                  ".." + std::to_string(end) + " (" + std::to_string(end - begin) +
                                  " walk runs), it holds " + std::to_string(parts[i].walks.size()));
  }
  std::string missing;
  for (std::size_t k = 0; k < n; ++k)
    if (seen[k].empty()) missing += (missing.empty() ? "" : "; ") + Shard{k, n}.text();
  if (!missing.empty()) throw std::invalid_argument("shard " + missing + ": no results.json among the folders given");
}
}  // namespace

SweepResults merge_results(std::vector<SweepResults> parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw std::invalid_argument("merge needs at least one results folder");
  for (std::size_t i = 1; i < parts.size(); ++i)
    if (parts[i].provenance.config_hash != parts[0].provenance.config_hash ||
        parts[i].provenance.total_jobs != parts[0].provenance.total_jobs)
      throw std::invalid_argument("results to merge come from different sweeps (config hash " +
                                  parts[0].provenance.config_hash + " vs " + parts[i].provenance.config_hash + ")");
  const bool sharded =
      std::any_of(parts.begin(), parts.end(), [](const auto& p) { return !p.provenance.shard.empty(); });
  if (sharded) check_shards(parts, names);
  SweepResults out = std::move(parts.front());
  auto& notes = out.provenance.settings_not_applied;
  for (std::size_t i = 1; i < parts.size(); ++i) {
    for (auto& w : parts[i].walks) out.walks.push_back(std::move(w));
    const auto& more = parts[i].provenance.settings_not_applied;
    notes.insert(notes.end(), more.begin(), more.end());
  }
  std::sort(notes.begin(), notes.end());  // each shard saw the ones of its own jobs
  notes.erase(std::unique(notes.begin(), notes.end()), notes.end());
  std::sort(out.walks.begin(), out.walks.end(), [](const auto& a, const auto& b) { return a.job < b.job; });
  for (std::size_t i = 0; i < out.walks.size(); ++i) {
    if (out.walks[i].job != i)
      throw std::invalid_argument(out.walks[i].job < i
                                      ? "job " + std::to_string(out.walks[i].job) + " appears in two shards"
                                      : "job " + std::to_string(i) + " is missing from the shards");
  }
  if (out.walks.size() != out.provenance.total_jobs)
    throw std::invalid_argument("the shards hold " + std::to_string(out.walks.size()) + " of " +
                                std::to_string(out.provenance.total_jobs) + " jobs");
  out.provenance.shard.clear();
  return out;
}

}  // namespace pdr::experiments
