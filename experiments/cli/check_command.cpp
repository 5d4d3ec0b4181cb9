// pdrbench check RESULTS --baseline BASELINE: the CI regression gate's command. It reads both
// results (statistics recomputed), has experiments::judge_gate (experiments/gate.hpp,
// docs/ci-gate.md) judge them, and prints a line per mean that moved by more than the tolerance,
// the cells whose walks fail, what was not compared and a summary. Exit 1 when the gate fails,
// 2 for results that cannot be compared or bad arguments.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "datasets/formats/csv_text.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/gate.hpp"
#include "experiments/sweep_statistics.hpp"
#include "reports/results_json.hpp"
#include "reports/tables.hpp"

namespace pdr::cli {

namespace {
struct CheckCli {
  std::string results;
  std::string baseline;
  experiments::GateSettings gate;
};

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

std::string format_p(double p) { return std::isfinite(p) ? (p < 1e-4 ? "< 1e-4" : reports::fixed(p, 4)) : "-"; }

/// The bracket after a mean's line: how many values, and the companion p or why no test ran.
std::string detail(const experiments::GateCheck& x) {
  using experiments::GateTest;
  if (x.test == GateTest::kWelch)
    return std::to_string(x.n_now) + " vs " + std::to_string(x.n_base) + " walks" +
           (x.not_computable.empty() ? "" : ", not computable: " + x.not_computable);
  const std::string pairs = std::to_string(x.n_now) + " pairs";
  if (x.identical) return pairs + ", identical";
  if (x.test == GateTest::kPaired) return pairs + ": too few to test";
  return pairs + ", Shapiro-Wilk p of the differences " + format_p(x.p_shapiro_wilk) +
         (x.test == GateTest::kPairedT ? ", Wilcoxon p " : ", paired t p ") + format_p(x.p_companion);
}

int check(const CheckCli& o) {
  try {  // before reading: a bad option is named as the user wrote it
    experiments::check_gate_settings(o.gate);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--") + e.what());
  }
  const auto now = read_results(o.results);
  const auto base = read_results(o.baseline);
  const auto v = experiments::judge_gate(now, base, o.gate, o.results);
  for (const auto& x : v.checks) {
    if (!x.moved) continue;
    char line[256];
    std::snprintf(line, sizeof line, "%-10s %-18s %-4s %s: %.5f -> %.5f (%+.1f %%), %s p = %s, Holm p = %s",
                  x.worse     ? "WORSE"
                  : x.rel > 0 ? "moved"
                              : "better",
                  x.algorithm.c_str(), x.config.c_str(), x.quantity.c_str(), x.mean_base, x.mean_now, 100.0 * x.rel,
                  experiments::gate_test_name(x.test), format_p(x.p).c_str(), format_p(x.p_holm).c_str());
    std::cout << line << (x.significant ? "" : " (not significant)") << " [" << detail(x) << "]\n";
  }
  for (const auto& f : v.failures)
    std::cout << "FAILED     " << f.algorithm << " " << f.config << ": " << f.more_failed << " more of its " << f.walks
              << " walks fail than in the baseline (" << f.first << ")\n";
  const bool strict = o.gate.require_all;
  if (!v.unguarded.empty()) {
    std::cout << "Not compared (" << v.unguarded.size() << "; nothing guards them"
              << (strict ? ", --require-all: a failure" : "") << "):\n";
    for (const auto& u : v.unguarded) std::cout << (strict ? "UNGUARDED  " : "  ") << u << "\n";
  }
  std::cout << "pdrbench check: " << v.cell_checks << " cell means compared and " << v.checks.size() - v.cell_checks
            << " per algorithm over all configurations ("
            << (v.paired_cells == 0                  ? "no walks shared with the baseline: Welch"
                : v.paired_cells == v.baseline_cells ? "same walks as the baseline: paired on per-walk differences"
                                                     : "some cells paired, the others Welch")
            << "), " << v.moved << " moved by more than " << reports::fixed(100.0 * o.gate.tolerance, 1) << " %, "
            << v.regressions << " significantly worse (alpha " << reports::fixed(o.gate.alpha, 3)
            << ", Holm across the " << v.tested << " tested)"
            << (v.failures.empty() ? "" : ", " + std::to_string(v.failures.size()) + " cells with walks failing")
            << (v.unguarded.empty() ? "" : ", " + std::to_string(v.unguarded.size()) + " not compared") << "\n";
  return v.passed() ? 0 : 1;
}
}  // namespace

void add_check_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<CheckCli>();
  auto* sub =
      app.add_subcommand("check", "Compare a run with a baseline; exit 1 when a cell mean got significantly worse");
  sub->add_option("RESULTS", o->results, "results.json of the run (or its folder)")->required();
  sub->add_option("--baseline,-b", o->baseline, "results.json of the baseline, e.g. reports/baselines/paper.json")
      ->required();
  sub->add_option("--tolerance", o->gate.tolerance, "Relative worsening of a mean that counts (0.1 = 10 %)");
  sub->add_option("--alpha", o->gate.alpha, "Significance level, after Holm's adjustment across the cells");
  sub->add_flag("--require-all", o->gate.require_all,
                "Fail (exit 1) when a cell or quantity of the run has nothing in the baseline to compare with");
  sub->callback([o, &exit_code] { exit_code = check(*o); });
}

}  // namespace pdr::cli
