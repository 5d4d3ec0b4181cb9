#include "experiments/gate.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include "experiments/truth_report.hpp"
#include "stats/descriptive.hpp"
#include "stats/multiple_comparisons.hpp"
#include "stats/nonparametric.hpp"
#include "stats/shapiro_wilk.hpp"
#include "stats/t_tests.hpp"

namespace pdr::experiments {

namespace {
/// What the gate compares in a cell: EP and abs(ED) (kept after the sweep's outlier removal)
/// where walks are judged on a length, else the figure of the dataset's own ground truth
/// (gated_truth_figure: ATE, footstep error, loop closure), which EP and ED of a walk without
/// a true length are not.
struct GateQuantity {
  std::string key;                        ///< "EP", "abs_ED" or a truth figure ("ate_2d_m")
  std::optional<reports::Metric> metric;  ///< EP or abs(ED); none: the truth figure `key`
  std::string title() const { return metric ? reports::metric_title(*metric) : key; }
};

/// One quantity's kept values, by walk ("<dataset>/<walk>", as the same walk of another run
/// names it).
using WalkValues = std::map<std::string, double>;

/// The walks of one cell: every walk id, the dataset kinds, the walks that failed, and per
/// quantity the kept values by walk.
struct CellWalks {
  std::set<std::string> ids;
  std::set<std::string> kinds;
  std::map<std::string, std::string> failed;  ///< walk -> reason
  std::vector<WalkValues> kept;               ///< indexed like the cell's quantities
};

/// The walk as the same walk of another run names it.
std::string walk_key(const reports::WalkRecord& x) { return x.dataset + "/" + x.walk; }

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

double mean_of(const WalkValues& kept) {
  std::vector<double> v;
  for (const auto& [walk, x] : kept) v.push_back(x);
  return stats::mean(v);
}

/// The cell's quantities, from the baseline's walks: their truth figure when every walk that ran
/// holds it (a catalog dataset), else EP and abs(ED).
std::vector<GateQuantity> gate_quantities(const reports::SweepResults& base, const reports::Cell& c) {
  std::optional<std::string> figure;
  bool all = true, any = false;
  for (const auto& x : base.walks) {
    if (x.algorithm != c.algorithm || x.config != c.config || !x.ok()) continue;
    const auto f = gated_truth_figure(x.truth_kind);
    any = true;
    all = all && f && x.truth_value(*f) && (!figure || *figure == *f);
    if (f) figure = f;
  }
  if (any && all) return {GateQuantity{*figure, std::nullopt}};
  std::vector<GateQuantity> q;
  for (auto m : reports::kMetrics) q.push_back(GateQuantity{reports::metric_key(m), m});
  return q;
}

/// The walks of cell `c` in `r`, the kept values of each of its quantities `qs`.
CellWalks cell_walks(const reports::SweepResults& r, const reports::Cell& c, const std::vector<GateQuantity>& qs) {
  CellWalks w;
  w.kept.resize(qs.size());
  for (const auto& x : r.walks) {
    if (x.algorithm != c.algorithm || x.config != c.config) continue;
    const auto id = walk_key(x);
    w.ids.insert(id);
    w.kinds.insert(x.dataset);
    if (!x.ok()) {
      w.failed[id] = x.failure;
      continue;
    }
    for (std::size_t i = 0; i < qs.size(); ++i) {
      if (const auto m = qs[i].metric) {
        const auto& removed = c.of(*m).removed_walks;
        if (std::find(removed.begin(), removed.end(), x.walk) != removed.end()) continue;
        if (const auto v = reports::metric_of(x, *m)) w.kept[i][id] = *v;
      } else if (const auto v = x.truth_value(qs[i].key); v && std::isfinite(*v)) {
        w.kept[i][id] = *v;  // the owners score every walk: no outlier removal
      }
    }
  }
  return w;
}

/// Paired test on the per-walk differences now - base over the walks kept in both.
void paired_test(const WalkValues& now, const WalkValues& base, GateCheck& c) {
  std::vector<double> a, b;
  for (const auto& [walk, v] : now)
    if (const auto it = base.find(walk); it != base.end()) {
      a.push_back(v);
      b.push_back(it->second);
    }
  c.test = GateTest::kPaired;
  c.n_now = c.n_base = a.size();
  if (a == b) {
    c.identical = true;
    return;
  }
  if (a.size() < 3) return;  // too few to test
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const bool constant = std::all_of(d.begin(), d.end(), [&](double x) { return x == d[0]; });
  // Shapiro-Wilk is defined up to 5000 values (stats/shapiro_wilk.hpp); beyond, the t-test's
  // normality of the mean holds by the central limit theorem.
  const double sw_p = constant || d.size() > 5000 ? 1.0 : stats::shapiro_wilk(d).p;
  const double t_p = constant ? 0.0 : stats::paired_t_test(a, b).p;  // a constant shift is certain
  const double w_p = stats::wilcoxon_signed_rank(a, b).p;
  const bool normal = sw_p >= kGateNormalityAlpha;
  c.test = normal ? GateTest::kPairedT : GateTest::kWilcoxon;
  c.p = normal ? t_p : w_p;
  c.p_shapiro_wilk = sw_p;
  c.p_companion = normal ? w_p : t_p;
  c.tested = true;
}

void welch_test(const WalkValues& now, const WalkValues& base, GateCheck& c) {
  std::vector<double> a, b;
  for (const auto& [walk, v] : now) a.push_back(v);
  for (const auto& [walk, v] : base) b.push_back(v);
  c.test = GateTest::kWelch;
  c.n_now = a.size();
  c.n_base = b.size();
  try {
    c.p = stats::welch_t_test(a, b).p;
    c.tested = true;
  } catch (const std::invalid_argument& e) {
    c.not_computable = e.what();
  }
}

/// The paired test of `now` against `base` on the walks held in both (now - base), or Welch's
/// test on all values when `paired` is false; Holm and the verdict are judge_gate's.
GateCheck judge_mean(const std::string& algorithm, const std::string& config, const std::string& quantity,
                     const WalkValues& now, const WalkValues& base, bool paired) {
  GateCheck x;
  x.algorithm = algorithm;
  x.config = config;
  x.quantity = quantity;
  x.mean_base = mean_of(base);
  x.mean_now = mean_of(now);
  x.rel = x.mean_base != 0.0 ? (x.mean_now - x.mean_base) / std::abs(x.mean_base) : (x.mean_now > 0.0 ? INFINITY : 0.0);
  (paired ? paired_test : welch_test)(now, base, x);
  return x;
}

}  // namespace

const char* gate_test_name(GateTest t) {
  switch (t) {
    case GateTest::kPaired:
      return "paired";
    case GateTest::kPairedT:
      return "paired t";
    case GateTest::kWilcoxon:
      return "Wilcoxon";
    case GateTest::kWelch:
      return "Welch";
  }
  return "?";
}

void check_gate_settings(const GateSettings& s) {
  if (!(s.tolerance >= 0.0)) throw std::invalid_argument("tolerance must not be negative");
  if (!(s.alpha > 0.0 && s.alpha < 1.0)) throw std::invalid_argument("alpha must lie in (0, 1)");
}

GateVerdict judge_gate(const reports::SweepResults& now, const reports::SweepResults& base,
                       const GateSettings& settings, const std::string& run_name) {
  check_gate_settings(settings);
  GateVerdict v;
  v.require_all = settings.require_all;
  v.baseline_cells = base.cells.size();
  for (const auto& c : now.cells)
    if (base.find_cell(c.algorithm, c.config) == base.cells.size())
      v.unguarded.push_back(c.algorithm + " " + c.config + ": no such cell in the baseline");
  struct Pool {
    WalkValues now, base;  ///< kept values by walk
    bool paired = true;
  };
  std::map<std::pair<std::string, std::string>, Pool> pools;  ///< by algorithm label and quantity
  for (const auto& b : base.cells) {
    const auto i = now.find_cell(b.algorithm, b.config);
    if (i == now.cells.size())
      throw std::invalid_argument(run_name + ": no cell " + b.algorithm + " " + b.config + ", which the baseline has");
    const auto& c = now.cells[i];
    const auto qs = gate_quantities(base, b);
    const auto wb = cell_walks(base, b, qs), wn = cell_walks(now, c, qs);
    const std::string where = run_name + ": cell " + b.algorithm + " " + b.config;
    if (wb.kinds != wn.kinds)
      throw std::invalid_argument(where + " holds " + joined(wn.kinds) + " walks, the baseline " + joined(wb.kinds) +
                                  ": results of another dataset are not checked against this baseline");
    std::size_t shared = 0;
    for (const auto& id : wn.ids) shared += wb.ids.count(id);
    const bool paired = shared > 0;
    if (paired && (wn.ids != wb.ids))
      throw std::invalid_argument(where + " shares " + std::to_string(shared) + " of its " +
                                  std::to_string(wn.ids.size()) + " walks with the baseline's " +
                                  std::to_string(wb.ids.size()) + ": neither paired nor independent");
    v.paired_cells += paired;
    // A walk that ran in the baseline and fails now is a regression whatever the means say;
    // without shared walks, more failures than the baseline's.
    GateFailure f{b.algorithm, b.config, 0, wn.ids.size(), ""};
    for (const auto& [id, why] : wn.failed)
      if (paired && wb.ids.count(id) && !wb.failed.count(id) && f.more_failed++ == 0) f.first = id + ": " + why;
    if (!paired && wn.failed.size() > wb.failed.size()) {
      f.more_failed = wn.failed.size() - wb.failed.size();
      f.first = wn.failed.begin()->first + ": " + wn.failed.begin()->second;
    }
    if (f.more_failed > 0) v.failures.push_back(f);
    for (std::size_t k = 0; k < qs.size(); ++k) {
      const auto& q = qs[k];
      const bool summarized = !q.metric || (b.of(*q.metric).summary && c.of(*q.metric).summary);
      if (summarized && !wn.kept[k].empty() && !wb.kept[k].empty()) {
        v.checks.push_back(judge_mean(b.algorithm, b.config, q.title(), wn.kept[k], wb.kept[k], paired));
      } else {
        const bool in_run = wn.kept[k].empty() || (q.metric && !c.of(*q.metric).summary);
        v.unguarded.push_back(b.algorithm + " " + b.config + " " + q.title() + ": " +
                              (!summarized ? "no summary statistics" : "no walk kept") + " in " +
                              (in_run ? "the run" : "the baseline"));
      }
      auto& pool = pools[{b.algorithm, q.title()}];
      pool.paired = pool.paired && paired;
      pool.now.insert(wn.kept[k].begin(), wn.kept[k].end());
      pool.base.insert(wb.kept[k].begin(), wb.kept[k].end());
    }
  }
  // Each algorithm over all its configurations (the values each cell kept), per quantity: the
  // real walks give 2 walks per cell, too few for a test, and 28 per algorithm; a trajectory
  // figure pools the catalog's trajectory datasets.
  v.cell_checks = v.checks.size();
  for (const auto& [key, pool] : pools)
    if (!pool.now.empty() && !pool.base.empty())
      v.checks.push_back(judge_mean(key.first, "all", key.second, pool.now, pool.base, pool.paired));
  // Holm across the means that were tested: a mean whose values did not change cannot raise a
  // false alarm, so it does not dilute the others.
  std::vector<double> p;
  for (const auto& x : v.checks)
    if (x.tested) p.push_back(x.p);
  const auto adjusted = stats::holm_adjust(p);
  v.tested = p.size();
  std::size_t k = 0;
  for (auto& x : v.checks) {
    if (x.tested) x.p_holm = adjusted[k++];
    x.moved = !(std::abs(x.rel) <= settings.tolerance);  // a NaN change counts as moved
    x.significant = x.p_holm < settings.alpha;
    x.worse = x.moved && x.rel > 0.0 && x.significant;
    v.moved += x.moved;
    v.regressions += x.worse;
  }
  return v;
}

}  // namespace pdr::experiments
