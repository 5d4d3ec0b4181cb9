// pdrbench check RESULTS --baseline BASELINE: the CI regression gate. A cell fails when its mean
// got worse by more than the relative tolerance AND Welch's test on the per-walk values of both
// files (after the same outlier removal) finds the change significant.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/results.hpp"
#include "reports/atomic_file.hpp"
#include "reports/results_json.hpp"
#include "reports/tables.hpp"
#include "stats/t_tests.hpp"

namespace pdr::cli {

namespace {
struct CheckCli {
  std::string results;
  std::string baseline;
  double tolerance = 0.1;
  double alpha = 0.05;
};

reports::SweepResults read_results(const std::string& where) {
  namespace fs = std::filesystem;
  const auto path = fs::is_directory(where) ? (fs::path(where) / "results.json").string() : where;
  std::string text;
  try {
    text = reports::read_file(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  auto r = reports::results_from_json(text, path);
  experiments::compute_statistics(r);
  return r;
}

int check(const CheckCli& o) {
  if (!(o.tolerance >= 0.0)) throw std::invalid_argument("--tolerance must not be negative");
  if (!(o.alpha > 0.0 && o.alpha < 1.0)) throw std::invalid_argument("--alpha must lie in (0, 1)");
  const auto now = read_results(o.results);
  const auto base = read_results(o.baseline);
  std::size_t regressions = 0, moved = 0, checked = 0;
  for (const auto& b : base.cells) {
    const auto i = now.find_cell(b.algorithm, b.config);
    if (i == now.cells.size())
      throw std::invalid_argument(o.results + ": no cell " + b.algorithm + " " + b.config + ", which the baseline has");
    const auto& c = now.cells[i];
    for (auto m : reports::kMetrics) {
      const auto& sb = b.of(m);
      const auto& sn = c.of(m);
      if (!sb.summary || !sn.summary) continue;
      ++checked;
      const double mb = sb.summary->mean, mn = sn.summary->mean;
      const double rel = mb != 0.0 ? (mn - mb) / std::abs(mb) : (mn > 0.0 ? INFINITY : 0.0);
      if (std::abs(rel) <= o.tolerance) continue;
      ++moved;
      std::string verdict;
      double p = std::nan("");
      try {
        p = stats::welch_t_test(sn.kept, sb.kept).p;
      } catch (const std::invalid_argument& e) {
        verdict = std::string(" (Welch not computable: ") + e.what() + ")";
      }
      const bool significant = std::isfinite(p) && p < o.alpha;
      const bool worse = rel > 0.0 && significant;
      regressions += worse;
      char line[256];
      std::snprintf(line, sizeof line, "%-10s %-18s %-4s %s: %.5f -> %.5f (%+.1f %%), Welch p = %s", worse ? "WORSE" : rel > 0 ? "moved" : "better",
                    b.algorithm.c_str(), b.config.c_str(), reports::metric_title(m), mb, mn, 100.0 * rel,
                    std::isfinite(p) ? (p < 1e-4 ? "< 1e-4" : reports::fixed(p, 4).c_str()) : "-");
      std::cout << line << (significant ? "" : " (not significant)") << verdict << "\n";
    }
  }
  std::cout << "pdrbench check: " << checked << " cell means compared, " << moved << " moved by more than "
            << reports::fixed(100.0 * o.tolerance, 1) << " %, " << regressions << " significantly worse (alpha "
            << reports::fixed(o.alpha, 3) << ")\n";
  return regressions > 0 ? 1 : 0;
}
}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CheckCli>();
  auto* sub = app.add_subcommand("check", "Compare a run with a baseline; exit 1 when a cell mean got significantly worse");
  sub->add_option("RESULTS", o->results, "results.json of the run (or its folder)")->required();
  sub->add_option("--baseline,-b", o->baseline, "results.json of the baseline, e.g. reports/baselines/paper.json")->required();
  sub->add_option("--tolerance", o->tolerance, "Relative worsening of a mean that counts (0.1 = 10 %)");
  sub->add_option("--alpha", o->alpha, "Significance level of Welch's test");
  sub->callback([o, &exit_code] { exit_code = check(*o); });
}

}  // namespace pdr::cli
