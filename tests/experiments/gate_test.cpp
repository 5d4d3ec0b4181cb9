// The gate's judgement on small results built in code: which test judges a mean, its p against
// SciPy 1.10 (Debian's python3-scipy; the same tests as R's t.test, wilcox.test and
// shapiro.test), Holm's adjustment across the means, the tolerance, failing walks and results
// that cannot be compared.
#include "experiments/gate.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/sweep_statistics.hpp"

using pdr::experiments::GateSettings;
using pdr::experiments::GateTest;
using pdr::experiments::judge_gate;
using pdr::reports::SweepResults;

namespace {
/// One configuration's EP per walk; abs(ED) is the same in every run (0.1 + 0.001 i), so only
/// EP can move.
struct CellValues {
  std::string config;
  std::vector<double> ep;
};

/// Algorithm A on simulated walks "<config>-<prefix><i>", no outlier removal, statistics
/// computed as `pdrbench check` computes them after reading results.json.
SweepResults sweep(const std::vector<CellValues>& cells, const std::string& prefix = "w") {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {}}};
  r.statistics.outlier_rule = "none";
  std::size_t job = 0;
  for (const auto& c : cells) {
    r.configurations.push_back(c.config);
    for (std::size_t i = 0; i < c.ep.size(); ++i) {
      pdr::reports::WalkRecord w;
      w.job = job++;
      w.algorithm = "A";
      w.algorithm_id = "9IEZ";
      w.config = c.config;
      w.dataset = "simulated";
      w.walk = c.config + "-" + prefix + std::to_string(i);
      w.walk_id = w.dataset + "/" + w.walk;
      w.EP = c.ep[i];
      w.ED = -(0.1 + 0.001 * static_cast<double>(i));
      r.walks.push_back(w);
    }
  }
  pdr::experiments::compute_statistics(r);
  return r;
}

const pdr::experiments::GateCheck& check_of(const pdr::experiments::GateVerdict& v, const std::string& config,
                                            const std::string& quantity) {
  for (const auto& x : v.checks)
    if (x.config == config && x.quantity == quantity) return x;
  FAIL("no check of " << config << " " << quantity);
  throw std::logic_error("unreachable");
}

/// Relative agreement with SciPy's p of a t-test or of the exact signed-rank distribution.
bool p_close(double p, double reference) { return std::abs(p - reference) <= 1e-9 * reference; }
/// SciPy's shapiro runs Royston's AS R94 in single precision: its p agrees to float's digits.
bool sw_close(double p, double reference) { return std::abs(p - reference) <= 1e-5 * reference; }

// Baseline EP of 10 walks, and a run about 20 % worse walk by walk with differences
// 0.0037 ... 0.0067 m, none tied, Shapiro-Wilk p 0.219: paired t judges.
const std::vector<double> kBase{0.021, 0.034, 0.027, 0.019, 0.030, 0.025, 0.038, 0.023, 0.029, 0.032};
const std::vector<double> kWorse{0.0262, 0.0395, 0.0331, 0.0228, 0.0349, 0.0310, 0.0447, 0.0267, 0.0352, 0.0384};
}  // namespace

TEST_CASE("gate: the same walks with the same values are not worse and test nothing") {
  const auto base = sweep({{"C1", kBase}});
  const auto v = judge_gate(base, base);
  REQUIRE(v.checks.size() == 4);  // EP and |ED| of the cell, and of A over all configurations
  CHECK(v.cell_checks == 2);
  for (const auto& x : v.checks) {
    CHECK(x.test == GateTest::kPaired);
    CHECK(x.identical);
    CHECK(x.n_now == 10);
    CHECK_FALSE(x.tested);
    CHECK(x.p_holm == 1.0);
    CHECK(x.rel == 0.0);
    CHECK_FALSE(x.moved);
    CHECK_FALSE(x.worse);
  }
  CHECK(v.tested == 0);
  CHECK(v.paired_cells == 1);
  CHECK(v.regressions == 0);
  CHECK(v.passed());
}

TEST_CASE("gate: +20 % on the same walks with normal differences is judged worse by the paired t-test") {
  const auto v = judge_gate(sweep({{"C1", kWorse}}), sweep({{"C1", kBase}}));
  const auto& x = check_of(v, "C1", "EP");
  CHECK(x.test == GateTest::kPairedT);
  CHECK(x.rel == Approx(0.1960431654676258).epsilon(1e-12));  // 0.03325 / 0.0278 - 1
  // scipy.stats.ttest_rel(now, base).pvalue; shapiro(now - base).pvalue; wilcoxon(now, base).pvalue
  // (exact: all 10 differences positive, 2 / 2^10).
  CHECK(p_close(x.p, 5.1081341262520424e-08));
  CHECK(sw_close(x.p_shapiro_wilk, 0.21896374225616455));
  CHECK(p_close(x.p_companion, 0.001953125));
  // The cell and A over all configurations hold the same pairs: Holm doubles both p.
  CHECK(v.tested == 2);
  CHECK(p_close(x.p_holm, 2 * 5.1081341262520424e-08));
  CHECK(x.moved);
  CHECK(x.significant);
  CHECK(x.worse);
  CHECK(check_of(v, "all", "EP").worse);
  CHECK(check_of(v, "C1", "|ED|").identical);
  CHECK(v.regressions == 2);
  CHECK_FALSE(v.passed());
}

TEST_CASE("gate: skewed differences are judged by Wilcoxon's signed-rank test") {
  // Differences -0.0013, 0.0011 ... 0.0018 and two walks far worse (0.019, 0.035): Shapiro-Wilk
  // rejects normality, the signed-rank test (V = 52) finds the shift the t-test misses.
  const std::vector<double> d{-0.0013, 0.0011, 0.0012, 0.0014, 0.0015, 0.0016, 0.0017, 0.0018, 0.0190, 0.0350};
  std::vector<double> now(kBase.size());
  for (std::size_t i = 0; i < now.size(); ++i) now[i] = kBase[i] + d[i];
  const auto v = judge_gate(sweep({{"C1", now}}), sweep({{"C1", kBase}}));
  const auto& x = check_of(v, "C1", "EP");
  CHECK(x.test == GateTest::kWilcoxon);
  // scipy.stats.wilcoxon(now, base).pvalue (exact, 10 / 2^10; R's wilcox.test(paired = TRUE)
  // gives the same), shapiro(now - base).pvalue, ttest_rel(now, base).pvalue.
  CHECK(p_close(x.p, 0.009765625));
  CHECK(sw_close(x.p_shapiro_wilk, 5.3984334954293445e-05));
  CHECK(p_close(x.p_companion, 0.11939826898241226));
  CHECK(x.rel == Approx(0.22661870503597115).epsilon(1e-12));
  CHECK(p_close(x.p_holm, 2 * 0.009765625));
  CHECK(x.worse);
  CHECK_FALSE(v.passed());
}

TEST_CASE("gate: runs on other walks go through Welch's test, which needs a larger change") {
  // The same +20 % on walks the baseline does not hold (other seeds): no pairs, Welch p 0.072
  // by scipy.stats.ttest_ind(now, base, equal_var=False).
  const auto v = judge_gate(sweep({{"C1", kWorse}}, "other"), sweep({{"C1", kBase}}));
  const auto& x = check_of(v, "C1", "EP");
  CHECK(x.test == GateTest::kWelch);
  CHECK(x.n_now == 10);
  CHECK(x.n_base == 10);
  CHECK(p_close(x.p, 0.07224736153161118));
  CHECK(std::isnan(x.p_shapiro_wilk));
  CHECK(x.moved);
  CHECK_FALSE(x.significant);
  CHECK_FALSE(x.worse);
  CHECK(v.paired_cells == 0);
  // |ED| holds the same values under other names: Welch tests it too (t = 0, p = 1).
  CHECK(check_of(v, "C1", "|ED|").test == GateTest::kWelch);
  CHECK(check_of(v, "C1", "|ED|").p == Approx(1.0).margin(1e-12));
  CHECK(v.tested == 4);
  CHECK(v.passed());
  // Three times worse is significant for Welch as well.
  std::vector<double> tripled(kBase);
  for (auto& e : tripled) e *= 3.0;
  const auto big = judge_gate(sweep({{"C1", tripled}}, "other"), sweep({{"C1", kBase}}));
  CHECK(check_of(big, "C1", "EP").worse);
}

TEST_CASE("gate: Holm's adjustment across the means turns a lone p < alpha into not significant") {
  // C1 +20 % (p 5.1e-8), C2 +17.8 % (paired t p 0.0286 alone), C3 unchanged but for noise (p
  // 0.63), and A over all 30 walks: four tested means. Raw p by scipy.stats.ttest_rel (each
  // Shapiro-Wilk p > 0.1), adjusted by Holm's step-down (S. Holm, "A Simple Sequentially
  // Rejective Multiple Test Procedure", Scand. J. Statist. 1979; R's p.adjust(method = "holm")):
  // C2's p is the second largest, so x2 = 0.0573 > 0.05.
  const std::vector<double> b2{0.011, 0.014, 0.009, 0.013, 0.012, 0.010, 0.015, 0.008, 0.0125, 0.0115};
  const std::vector<double> n2{0.0151, 0.0128, 0.0121, 0.0142, 0.0156, 0.0109, 0.0173, 0.0138, 0.0100, 0.0149};
  const std::vector<double> b3{0.051, 0.047, 0.055, 0.049, 0.053, 0.046, 0.052, 0.050, 0.048, 0.054};
  const std::vector<double> n3{0.0531, 0.0453, 0.0558, 0.0464, 0.0543, 0.0492, 0.0511, 0.0504, 0.0465, 0.0559};
  const auto now = sweep({{"C1", kWorse}, {"C2", n2}, {"C3", n3}});
  const auto base = sweep({{"C1", kBase}, {"C2", b2}, {"C3", b3}});
  const auto v = judge_gate(now, base);
  CHECK(v.tested == 4);
  CHECK(v.cell_checks == 6);
  const auto& c1 = check_of(v, "C1", "EP");
  const auto& c2 = check_of(v, "C2", "EP");
  const auto& c3 = check_of(v, "C3", "EP");
  const auto& all = check_of(v, "all", "EP");
  for (const auto* x : {&c1, &c2, &c3, &all}) CHECK(x->test == GateTest::kPairedT);
  CHECK(p_close(c2.p, 0.028645379924938808));
  CHECK(p_close(c3.p, 0.6299039432578475));
  CHECK(p_close(all.p, 2.5293874244858937e-05));
  CHECK(p_close(c1.p_holm, 2.043253650500817e-07));
  CHECK(p_close(c2.p_holm, 0.057290759849877616));
  CHECK(p_close(c3.p_holm, 0.6299039432578475));
  CHECK(p_close(all.p_holm, 7.588162273457681e-05));
  CHECK(c1.worse);
  CHECK(c2.moved);
  CHECK_FALSE(c2.significant);
  CHECK_FALSE(c2.worse);
  CHECK_FALSE(c3.moved);   // +0.6 %
  CHECK_FALSE(all.moved);  // +8.7 % over all configurations, within 10 %
  CHECK(v.moved == 2);
  CHECK(v.regressions == 1);
  // A looser alpha lets C2 through Holm: 0.0573 < 0.06.
  GateSettings loose;
  loose.alpha = 0.06;
  const auto l = judge_gate(now, base, loose);
  CHECK(check_of(l, "C2", "EP").worse);
  CHECK(l.regressions == 2);
}

TEST_CASE("gate: a significant change within the tolerance is no failure") {
  // Every walk x1.05: +5 %, paired t p 1.3e-7 (scipy.stats.ttest_rel), within the 10 % default.
  std::vector<double> now(kBase);
  for (auto& e : now) e *= 1.05;
  const auto v = judge_gate(sweep({{"C1", now}}), sweep({{"C1", kBase}}));
  const auto& x = check_of(v, "C1", "EP");
  CHECK(x.test == GateTest::kPairedT);
  CHECK(p_close(x.p, 1.3391924143179315e-07));
  CHECK(x.significant);
  CHECK_FALSE(x.moved);
  CHECK_FALSE(x.worse);
  CHECK(v.moved == 0);
  CHECK(v.passed());
  GateSettings tight;
  tight.tolerance = 0.03;
  const auto t = judge_gate(sweep({{"C1", now}}), sweep({{"C1", kBase}}), tight);
  CHECK(check_of(t, "C1", "EP").worse);
  CHECK_FALSE(t.passed());
}

TEST_CASE("gate: an improvement is moved but not worse") {
  std::vector<double> now(kBase);
  for (auto& e : now) e *= 0.7;
  const auto v = judge_gate(sweep({{"C1", now}}), sweep({{"C1", kBase}}));
  const auto& x = check_of(v, "C1", "EP");
  CHECK(x.rel == Approx(-0.3).epsilon(1e-12));
  CHECK(x.moved);
  CHECK(x.significant);
  CHECK_FALSE(x.worse);
  CHECK(v.passed());
}

TEST_CASE("gate: a constant shift is certain, fewer than 3 pairs are not tested") {
  // Binary fractions, so that every difference is exactly 0.125.
  const auto v =
      judge_gate(sweep({{"C1", {0.625, 0.75, 0.875, 1.0, 1.125}}}), sweep({{"C1", {0.5, 0.625, 0.75, 0.875, 1.0}}}));
  const auto& x = check_of(v, "C1", "EP");
  // Shapiro-Wilk and the t-test are undefined for equal differences: normal by convention, p 0.
  CHECK(x.test == GateTest::kPairedT);
  CHECK(x.p_shapiro_wilk == 1.0);
  CHECK(x.p == 0.0);
  CHECK(x.worse);
  const auto two = judge_gate(sweep({{"C1", {0.02, 0.03}}}), sweep({{"C1", {0.01, 0.015}}}));
  const auto& y = check_of(two, "C1", "EP");
  CHECK(y.test == GateTest::kPaired);
  CHECK_FALSE(y.identical);
  CHECK_FALSE(y.tested);
  CHECK(y.moved);  // +100 %, but nothing to judge it by
  CHECK_FALSE(y.worse);
  CHECK(two.tested == 0);
}

TEST_CASE("gate: walks that ran in the baseline and fail now fail the gate") {
  const auto base = sweep({{"C1", kBase}});
  auto now = base;
  now.walks[3].failure = "diverged: non-finite state at sample 7";
  pdr::experiments::compute_statistics(now);
  const auto v = judge_gate(now, base);
  REQUIRE(v.failures.size() == 1);
  CHECK(v.failures[0].config == "C1");
  CHECK(v.failures[0].more_failed == 1);
  CHECK(v.failures[0].walks == 10);
  CHECK(v.failures[0].first == "simulated/C1-w3: diverged: non-finite state at sample 7");
  CHECK(v.regressions == 0);
  CHECK_FALSE(v.passed());
  // A walk failing in both is no regression.
  CHECK(judge_gate(now, now).passed());
}

TEST_CASE("gate: a cell the baseline lacks is unguarded, a failure only with require_all") {
  const auto base = sweep({{"C1", kBase}});
  const auto now = sweep({{"C1", kBase}, {"C2", kWorse}});
  const auto v = judge_gate(now, base);
  REQUIRE(v.unguarded.size() == 1);
  CHECK(v.unguarded[0] == "A C2: no such cell in the baseline");
  CHECK(v.passed());
  GateSettings strict;
  strict.require_all = true;
  CHECK_FALSE(judge_gate(now, base, strict).passed());
}

TEST_CASE("gate: results that cannot be compared, and settings out of range, throw") {
  const auto base = sweep({{"C1", kBase}, {"C2", kBase}});
  CHECK_THROWS_WITH(judge_gate(sweep({{"C1", kBase}}), base, {}, "run.json"),
                    "run.json: no cell A C2, which the baseline has");
  auto real = base;
  for (auto& w : real.walks) w.dataset = "real";
  CHECK_THROWS_WITH(judge_gate(real, base, {}, "run.json"),
                    Catch::Contains("run.json: cell A C1 holds real walks, the baseline simulated"));
  auto half = base;
  for (std::size_t i = 0; i < 5; ++i) half.walks[i].walk += "-other";
  CHECK_THROWS_WITH(judge_gate(half, base, {}, "run.json"),
                    Catch::Contains("run.json: cell A C1 shares 5 of its 10 walks with the baseline's 10"));
  GateSettings negative;
  negative.tolerance = -0.1;
  CHECK_THROWS_WITH(judge_gate(base, base, negative), "tolerance must not be negative");
  GateSettings one;
  one.alpha = 1.0;
  CHECK_THROWS_WITH(judge_gate(base, base, one), "alpha must lie in (0, 1)");
}
