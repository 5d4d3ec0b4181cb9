#pragma once
// The CI regression gate's judgement (docs/ci-gate.md): a run's results against a baseline's. A
// mean (EP or abs(ED), after the sweep's outlier removal; on a catalog dataset with a trajectory,
// footstep or loop truth, that truth's figure: gated_truth_figure) fails when it got worse by
// more than the relative tolerance AND the change is significant after Holm's adjustment across
// every mean tested. A cell where walks that ran in the baseline fail now fails too.
//
// Which test judges a mean:
// - the run and the baseline hold the same walks in the cell (same dataset, ids and seeds): the
//   per-walk differences, over the walks kept in both. Paired t-test, unless Shapiro-Wilk
//   rejects normality of the differences (p < 0.05), then the Wilcoxon signed-rank test (R's
//   wilcox.test(paired = TRUE)); the other test's p is kept beside.
// - they share no walk (other seeds, other recordings of the same kind): Welch's test on the
//   kept values.
// Besides each cell, each algorithm is judged over all its configurations (the values its cells
// kept), per quantity, in the same Holm family: the real walks give two walks per cell and 28
// per algorithm; the catalog's trajectory datasets pool their ATE.
// Cells of the run the baseline lacks (a new algorithm or configuration), and quantities without
// values on one side, are listed as unguarded; require_all makes them a failure.
// Pure: results in, verdict out; `pdrbench check` reads the files and prints it.
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace pdr::experiments {

struct GateSettings {
  double tolerance = 0.1;    ///< relative worsening of a mean that counts (0.1 = 10 %)
  double alpha = 0.05;       ///< significance level after Holm's adjustment
  bool require_all = false;  ///< a cell or quantity of the run the baseline does not guard fails
};
inline constexpr GateSettings kDefaultGate{};

/// Throws std::invalid_argument naming the setting ("tolerance must not be negative", "alpha
/// must lie in (0, 1)"): the CLI's options carry the same names.
void check_gate_settings(const GateSettings& s);

/// Shapiro-Wilk on the paired differences: below this p the Wilcoxon signed-rank test judges
/// instead of the paired t-test (docs/ci-gate.md).
inline constexpr double kGateNormalityAlpha = 0.05;

enum class GateTest {
  kPaired,    ///< same walks, but identical values or fewer than 3 pairs: no test
  kPairedT,   ///< paired t-test on the per-walk differences
  kWilcoxon,  ///< Wilcoxon signed-rank (R's wilcox.test(paired = TRUE)), Shapiro-Wilk rejected
  kWelch,     ///< no walk shared: Welch's test on the kept values
};
const char* gate_test_name(GateTest t);  ///< "paired", "paired t", "Wilcoxon", "Welch"

/// One mean (a cell's, or an algorithm's over all configurations: config "all") and the test
/// that judged it.
struct GateCheck {
  std::string algorithm, config, quantity;  ///< quantity: "EP", "|ED|" or the truth figure's key
  double mean_base = 0.0, mean_now = 0.0;
  double rel = 0.0;  ///< (now - base) / |base|
  GateTest test = GateTest::kPaired;
  std::size_t n_now = 0, n_base = 0;  ///< values on each side (paired: both the pairs)
  bool identical = false;             ///< paired values all equal: nothing moved
  bool tested = false;                ///< false: identical, too few pairs or not computable (outside Holm's family)
  double p = 1.0;                     ///< of the judging test; 1 when not tested
  /// Paired tests: Shapiro-Wilk's p of the differences (1 for a constant shift) and the p of the
  /// test that did not judge (Wilcoxon beside the t-test, and the reverse); NaN otherwise.
  double p_shapiro_wilk = NAN, p_companion = NAN;
  std::string not_computable;  ///< Welch: why no p (too few values, constant data)
  double p_holm = 1.0;         ///< Holm-adjusted across the tested means; 1 when not tested
  bool moved = false;          ///< |rel| > tolerance (or NaN)
  bool significant = false;    ///< p_holm < alpha
  bool worse = false;          ///< moved, up and significant: a regression
};

/// Walks that ran in the baseline and fail now: a regression whatever the means say.
struct GateFailure {
  std::string algorithm, config;
  std::size_t more_failed = 0;  ///< walks failing beyond the baseline's
  std::size_t walks = 0;        ///< walks of the cell in the run
  std::string first;            ///< "<walk id>: <reason>" of one of them
};

struct GateVerdict {
  std::vector<GateCheck> checks;  ///< the cells' means, then the per-algorithm ones
  std::size_t cell_checks = 0;    ///< how many of `checks` are cells
  std::vector<GateFailure> failures;
  std::vector<std::string> unguarded;  ///< "<cell> [quantity]: why nothing was compared"
  std::size_t paired_cells = 0;        ///< cells judged on the same walks
  std::size_t baseline_cells = 0;
  std::size_t tested = 0;  ///< means in Holm's family
  std::size_t moved = 0;
  std::size_t regressions = 0;  ///< means significantly worse beyond the tolerance
  bool require_all = false;
  bool passed() const { return regressions + failures.size() + (require_all ? unguarded.size() : 0) == 0; }
};

/// The run against the baseline. Throws std::invalid_argument (naming `run_name`, e.g. the
/// run's file) for results that cannot be compared: a cell of the baseline missing from the run,
/// walks of another dataset kind in a cell, or a cell sharing some walks with the baseline but
/// not all; and for settings out of range (check_gate_settings). Both results need
/// compute_statistics first (the cells' outlier removal and summaries).
GateVerdict judge_gate(const reports::SweepResults& now, const reports::SweepResults& base,
                       const GateSettings& settings = kDefaultGate, const std::string& run_name = "run");

}  // namespace pdr::experiments
