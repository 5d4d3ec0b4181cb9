// pdrbench check RESULTS --baseline BASELINE: the CI regression gate. A cell's mean (EP or
// abs(ED), after the sweep's outlier removal; on a catalog dataset with a trajectory, footstep or
// loop truth, that truth's figure: experiments::gated_truth_figure) fails when it got worse by
// more than the relative tolerance AND the change is significant after Holm's adjustment across
// every cell checked. A cell where walks that ran in the baseline fail now fails too.
//
// Which test judges a cell (docs/ci-gate.md):
// - the run and the baseline hold the same walks in the cell (same dataset, ids and seeds): the
//   per-walk differences, over the walks kept in both. Paired t-test, unless Shapiro-Wilk
//   rejects normality of the differences (p < 0.05), then the Wilcoxon signed-rank test (R's
//   wilcox.test(paired = TRUE)); both p values are printed.
// - they share no walk (other seeds, other recordings of the same kind): Welch's test on the
//   kept values.
// Besides each cell, each algorithm is judged over all its configurations (the values its cells
// kept), per quantity, in the same Holm family: the real walks give two walks per cell and 28
// per algorithm; the catalog's trajectory datasets pool their ATE.
// Cells of the run the baseline lacks (a new algorithm or configuration), and quantities without
// values on one side, are listed under "Not compared"; --require-all makes them a failure.
// Results that cannot be compared exit 2 with a message: a cell of the baseline missing from the
// run, walks of another dataset kind (simulated, real, emulated) in a cell, or a cell that
// shares some walks with the baseline but not all.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "datasets/csv_text.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/results.hpp"
#include "experiments/truth_report.hpp"
#include "reports/atomic_file.hpp"
#include "reports/results_json.hpp"
#include "reports/tables.hpp"
#include "stats/multiple_comparisons.hpp"
#include "stats/nonparametric.hpp"
#include "stats/shapiro_wilk.hpp"
#include "stats/t_tests.hpp"

namespace pdr::cli {

namespace {
struct CheckCli {
  std::string results;
  std::string baseline;
  double tolerance = 0.1;
  double alpha = 0.05;
  bool require_all = false;  ///< a cell of the run the baseline does not guard fails the check
};

constexpr double kNormalityAlpha = 0.05;  // Shapiro-Wilk on the differences: below, Wilcoxon judges

reports::SweepResults read_results(const std::string& where) {
  namespace fs = std::filesystem;
  const auto path = fs::is_directory(where) ? (fs::path(where) / "results.json").string() : where;
  std::string text;
  try {
    text = datasets::read_text_file(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  auto r = reports::results_from_json(text, path);
  experiments::compute_statistics(r);
  return r;
}

/// What the gate compares in a cell: EP and abs(ED) (kept after the sweep's outlier removal)
/// where walks are judged on a length, else the figure of the dataset's own ground truth
/// (experiments::gated_truth_figure: ATE, footstep error, loop closure), which EP and ED of a
/// walk without a true length are not.
struct Quantity {
  std::string key;                        ///< "EP", "abs_ED" or a truth figure ("ate_2d_m")
  std::optional<reports::Metric> metric;  ///< EP or abs(ED); none: the truth figure `key`
  std::string title() const { return metric ? reports::metric_title(*metric) : key; }
};

/// The walk as the same walk of another run names it.
std::string walk_key(const reports::WalkRecord& x) { return x.dataset + "/" + x.walk; }

/// The cell's quantities, from the baseline's walks: their truth figure when every walk that ran
/// holds it (a catalog dataset), else EP and abs(ED).
std::vector<Quantity> quantities(const reports::SweepResults& base, const reports::Cell& c) {
  std::optional<std::string> figure;
  bool all = true, any = false;
  for (const auto& x : base.walks) {
    if (x.algorithm != c.algorithm || x.config != c.config || !x.ok()) continue;
    const auto f = experiments::gated_truth_figure(x.truth_kind);
    any = true;
    all = all && f && x.truth_value(*f) && (!figure || *figure == *f);
    if (f) figure = f;
  }
  if (any && all) return {Quantity{*figure, std::nullopt}};
  std::vector<Quantity> q;
  for (auto m : reports::kMetrics) q.push_back(Quantity{reports::metric_key(m), m});
  return q;
}

/// The walks of one cell: every walk id, the dataset kinds, the walks that failed, and per
/// quantity the kept values by walk.
struct CellWalks {
  std::set<std::string> ids;
  std::set<std::string> kinds;
  std::map<std::string, std::string> failed;  ///< walk -> reason
  std::vector<std::map<std::string, double>> kept;  ///< indexed like the cell's quantities
};

CellWalks cell_walks(const reports::SweepResults& r, const reports::Cell& c, const std::vector<Quantity>& qs) {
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

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const auto& x : s) out += (out.empty() ? "" : ", ") + x;
  return out;
}

/// One cell and metric: the means, the test that judged it and its p (1 when nothing moved).
struct CellCheck {
  std::string algorithm, config, quantity;
  double mean_base = 0.0, mean_now = 0.0, rel = 0.0;
  std::string test;   ///< "paired t", "Wilcoxon", "Welch"
  double p = 1.0;
  bool tested = false;  ///< false: identical values, too few pairs or not computable (outside Holm's family)
  std::string detail;  ///< n, the companion p, or why no test could be computed
};

std::string format_p(double p) { return std::isfinite(p) ? (p < 1e-4 ? "< 1e-4" : reports::fixed(p, 4)) : "-"; }

/// Paired test on the per-walk differences now - base over the walks kept in both.
void paired_test(const std::map<std::string, double>& now, const std::map<std::string, double>& base, CellCheck& c) {
  std::vector<double> a, b;
  for (const auto& [walk, v] : now)
    if (const auto it = base.find(walk); it != base.end()) {
      a.push_back(v);
      b.push_back(it->second);
    }
  c.detail = std::to_string(a.size()) + " pairs";
  if (a == b) {
    c.test = "paired";
    c.detail += ", identical";
    return;
  }
  if (a.size() < 3) {
    c.test = "paired";
    c.detail += ": too few to test";
    return;
  }
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  const bool constant = std::all_of(d.begin(), d.end(), [&](double x) { return x == d[0]; });
  const double sw_p = constant || d.size() > 5000 ? 1.0 : stats::shapiro_wilk(d).p;
  const double t_p = constant ? 0.0 : stats::paired_t_test(a, b).p;  // a constant shift is certain
  const double w_p = stats::wilcoxon_signed_rank(a, b).p;
  const bool normal = sw_p >= kNormalityAlpha;
  c.test = normal ? "paired t" : "Wilcoxon";
  c.p = normal ? t_p : w_p;
  c.tested = true;
  c.detail += ", Shapiro-Wilk p of the differences " + format_p(sw_p) + (normal ? ", Wilcoxon p " : ", paired t p ") +
              format_p(normal ? w_p : t_p);
}

void welch_test(const std::map<std::string, double>& now, const std::map<std::string, double>& base, CellCheck& c) {
  std::vector<double> a, b;
  for (const auto& [walk, v] : now) a.push_back(v);
  for (const auto& [walk, v] : base) b.push_back(v);
  c.test = "Welch";
  c.detail = std::to_string(a.size()) + " vs " + std::to_string(b.size()) + " walks";
  try {
    c.p = stats::welch_t_test(a, b).p;
    c.tested = true;
  } catch (const std::invalid_argument& e) {
    c.detail += std::string(", not computable: ") + e.what();
  }
}

double mean_of(const std::map<std::string, double>& kept) {
  std::vector<double> v;
  for (const auto& [walk, x] : kept) v.push_back(x);
  return stats::mean(v);
}

CellCheck judge(const std::string& algorithm, const std::string& config, const std::string& quantity,
                const std::map<std::string, double>& now, const std::map<std::string, double>& base, bool paired) {
  CellCheck x;
  x.algorithm = algorithm;
  x.config = config;
  x.quantity = quantity;
  x.mean_base = mean_of(base);
  x.mean_now = mean_of(now);
  x.rel = x.mean_base != 0.0 ? (x.mean_now - x.mean_base) / std::abs(x.mean_base) : (x.mean_now > 0.0 ? INFINITY : 0.0);
  (paired ? paired_test : welch_test)(now, base, x);
  return x;
}

int check(const CheckCli& o) {
  if (!(o.tolerance >= 0.0)) throw std::invalid_argument("--tolerance must not be negative");
  if (!(o.alpha > 0.0 && o.alpha < 1.0)) throw std::invalid_argument("--alpha must lie in (0, 1)");
  const auto now = read_results(o.results);
  const auto base = read_results(o.baseline);
  std::vector<CellCheck> checks;
  std::vector<std::string> failures;  ///< cells whose walks ran in the baseline and fail now
  std::vector<std::string> unguarded;  ///< cells or quantities of the run nothing was compared for
  for (const auto& c : now.cells)
    if (base.find_cell(c.algorithm, c.config) == base.cells.size())
      unguarded.push_back(c.algorithm + " " + c.config + ": no such cell in the baseline");
  std::size_t paired_cells = 0;
  struct Pool {
    std::map<std::string, double> now, base;  ///< kept values by walk
    bool paired = true;
  };
  std::map<std::pair<std::string, std::string>, Pool> pools;  ///< by algorithm label and quantity
  for (const auto& b : base.cells) {
    const auto i = now.find_cell(b.algorithm, b.config);
    if (i == now.cells.size())
      throw std::invalid_argument(o.results + ": no cell " + b.algorithm + " " + b.config + ", which the baseline has");
    const auto& c = now.cells[i];
    const auto qs = quantities(base, b);
    const auto wb = cell_walks(base, b, qs), wn = cell_walks(now, c, qs);
    const std::string where = o.results + ": cell " + b.algorithm + " " + b.config;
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
    paired_cells += paired;
    // A walk that ran in the baseline and fails now is a regression whatever the means say.
    std::size_t newly_failed = 0;
    std::string reason;
    for (const auto& [id, why] : wn.failed)
      if (paired && wb.ids.count(id) && !wb.failed.count(id) && newly_failed++ == 0) reason = id + ": " + why;
    if (!paired && wn.failed.size() > wb.failed.size()) {
      newly_failed = wn.failed.size() - wb.failed.size();
      reason = wn.failed.begin()->first + ": " + wn.failed.begin()->second;
    }
    if (newly_failed > 0)
      failures.push_back(b.algorithm + " " + b.config + ": " + std::to_string(newly_failed) + " more of its " +
                         std::to_string(wn.ids.size()) + " walks fail than in the baseline (" + reason + ")");
    for (std::size_t k = 0; k < qs.size(); ++k) {
      const auto& q = qs[k];
      const bool summarized = !q.metric || (b.of(*q.metric).summary && c.of(*q.metric).summary);
      if (summarized && !wn.kept[k].empty() && !wb.kept[k].empty())
        checks.push_back(judge(b.algorithm, b.config, q.title(), wn.kept[k], wb.kept[k], paired));
      else
        unguarded.push_back(b.algorithm + " " + b.config + " " + q.title() + ": " +
                            (!summarized ? "no summary statistics" : "no walk kept") + " in " +
                            (wn.kept[k].empty() || (q.metric && !c.of(*q.metric).summary) ? "the run" : "the baseline"));
      auto& pool = pools[{b.algorithm, q.title()}];
      pool.paired = pool.paired && paired;
      pool.now.insert(wn.kept[k].begin(), wn.kept[k].end());
      pool.base.insert(wb.kept[k].begin(), wb.kept[k].end());
    }
  }
  // Each algorithm over all its configurations (the values each cell kept), per quantity: the
  // real walks give 2 walks per cell, too few for a test, and 28 per algorithm; a trajectory
  // figure pools the catalog's trajectory datasets.
  const std::size_t cell_checks = checks.size();
  for (const auto& [key, pool] : pools)
    if (!pool.now.empty() && !pool.base.empty())
      checks.push_back(judge(key.first, "all", key.second, pool.now, pool.base, pool.paired));
  // Holm across the cells that were tested: a cell whose values did not change cannot raise a
  // false alarm, so it does not dilute the others.
  std::vector<double> p;
  for (const auto& x : checks)
    if (x.tested) p.push_back(x.p);
  const auto adjusted = stats::holm_adjust(p);
  std::vector<double> p_holm(checks.size(), 1.0);
  for (std::size_t i = 0, k = 0; i < checks.size(); ++i)
    if (checks[i].tested) p_holm[i] = adjusted[k++];
  std::size_t regressions = 0, moved = 0;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const auto& x = checks[i];
    if (std::abs(x.rel) <= o.tolerance) continue;
    ++moved;
    const bool significant = p_holm[i] < o.alpha;
    const bool worse = x.rel > 0.0 && significant;
    regressions += worse;
    char line[256];
    std::snprintf(line, sizeof line, "%-10s %-18s %-4s %s: %.5f -> %.5f (%+.1f %%), %s p = %s, Holm p = %s",
                  worse ? "WORSE" : x.rel > 0 ? "moved" : "better", x.algorithm.c_str(), x.config.c_str(),
                  x.quantity.c_str(), x.mean_base, x.mean_now, 100.0 * x.rel, x.test.c_str(),
                  format_p(x.p).c_str(), format_p(p_holm[i]).c_str());
    std::cout << line << (significant ? "" : " (not significant)") << " [" << x.detail << "]\n";
  }
  for (const auto& f : failures) std::cout << "FAILED     " << f << "\n";
  if (!unguarded.empty()) {
    std::cout << "Not compared (" << unguarded.size() << "; nothing guards them" << (o.require_all ? ", --require-all: a failure" : "") << "):\n";
    for (const auto& u : unguarded) std::cout << (o.require_all ? "UNGUARDED  " : "  ") << u << "\n";
  }
  std::cout << "pdrbench check: " << cell_checks << " cell means compared and " << checks.size() - cell_checks
            << " per algorithm over all configurations ("
            << (paired_cells == 0 ? "no walks shared with the baseline: Welch"
                                  : paired_cells == base.cells.size()
                                        ? "same walks as the baseline: paired on per-walk differences"
                                        : "some cells paired, the others Welch")
            << "), " << moved << " moved by more than " << reports::fixed(100.0 * o.tolerance, 1) << " %, "
            << regressions << " significantly worse (alpha " << reports::fixed(o.alpha, 3) << ", Holm across the "
            << p.size() << " tested)" << (failures.empty() ? "" : ", " + std::to_string(failures.size()) + " cells with walks failing")
            << (unguarded.empty() ? "" : ", " + std::to_string(unguarded.size()) + " not compared") << "\n";
  return regressions + failures.size() + (o.require_all ? unguarded.size() : 0) > 0 ? 1 : 0;
}
}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CheckCli>();
  auto* sub = app.add_subcommand("check", "Compare a run with a baseline; exit 1 when a cell mean got significantly worse");
  sub->add_option("RESULTS", o->results, "results.json of the run (or its folder)")->required();
  sub->add_option("--baseline,-b", o->baseline, "results.json of the baseline, e.g. reports/baselines/paper.json")->required();
  sub->add_option("--tolerance", o->tolerance, "Relative worsening of a mean that counts (0.1 = 10 %)");
  sub->add_option("--alpha", o->alpha, "Significance level, after Holm's adjustment across the cells");
  sub->add_flag("--require-all", o->require_all, "Fail (exit 1) when a cell or quantity of the run has nothing in the baseline to compare with");
  sub->callback([o, &exit_code] { exit_code = check(*o); });
}

}  // namespace pdr::cli
