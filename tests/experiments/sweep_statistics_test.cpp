#include "experiments/sweep_statistics.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using pdr::reports::Metric;
using pdr::reports::SweepResults;
using pdr::reports::WalkRecord;

namespace {
/// Two algorithms x two configurations, 10 walks per cell with EP = base + k/1000, ED = -EP.
SweepResults synthetic() {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {}}, {"B", "9IEZ+MAD", {}}};
  r.configurations = {"C00", "C33"};
  r.statistics.comparison_sets = {"same_algorithm", "same_configuration"};
  std::size_t job = 0;
  for (std::size_t w = 0; w < 10; ++w)
    for (const auto& conf : r.configurations)
      for (const auto& a : r.algorithms) {
        WalkRecord x;
        x.job = job++;
        x.algorithm = a.label;
        x.algorithm_id = a.id;
        x.config = conf;
        x.walk = conf + "-" + std::to_string(w);
        const double base = (a.label == "A" ? 0.02 : 0.1) + (conf == "C00" ? 0.01 : 0.0);
        x.EP = base + static_cast<double>(w) / 1000.0;
        x.ED = -*x.EP;
        r.walks.push_back(x);
      }
  return r;
}
}  // namespace

TEST_CASE("results: per-cell statistics, outliers and failures") {
  auto r = synthetic();
  // walk 9 of A/C33 becomes a far outlier, walk 8 of A/C33 fails
  for (auto& w : r.walks) {
    if (w.algorithm == "A" && w.config == "C33" && w.walk == "C33-9") w.EP = 5.0, w.ED = -5.0;
    if (w.algorithm == "A" && w.config == "C33" && w.walk == "C33-8") w.failure = "never at rest";
  }
  // with 9 values, one far value is beyond 3 sd only if the rest is tight: make it so
  pdr::experiments::compute_statistics(r);
  REQUIRE(r.cells.size() == 4);
  const auto& a00 = r.cells[r.find_cell("A", "C00")];
  CHECK(a00.of(Metric::kEP).kept.size() == 10);
  CHECK(a00.of(Metric::kEP).summary->mean == Approx(0.03 + 0.0045));
  CHECK(a00.of(Metric::kAbsED).summary->mean == Approx(0.03 + 0.0045));
  REQUIRE(a00.of(Metric::kEP).sw_W);
  const auto& a33 = r.cells[r.find_cell("A", "C33")];
  CHECK(a33.n_walks == 10);
  CHECK(a33.n_failed == 1);
  CHECK(a33.of(Metric::kEP).n_valid == 9);
  // mean of 9 values with one at 5: |5 - mean| = 8/9 * 4.98 and sd ~ 1.66: 2.67 sd, kept by 3 sigma
  CHECK(a33.of(Metric::kEP).removed_walks.empty());
  CHECK(r.failed() == 1);
  // every pair of the 4 cells on both metrics
  CHECK(r.all_pairs.size() == 12);
  // same_algorithm + same_configuration: 2 + 2 pairs per metric
  CHECK(r.comparisons.size() == 8);
  for (const auto& t : r.comparisons) REQUIRE(t.p_holm);
  r.statistics.all_pairs = false;  // a big grid's sweep: cells and named comparisons only
  pdr::experiments::compute_statistics(r);
  CHECK(r.all_pairs.empty());
  CHECK(r.comparisons.size() == 8);
  CHECK(r.cells.size() == 4);
}

TEST_CASE("results: the 3-sigma rule removes a far walk and names it") {
  auto r = synthetic();
  // 30 tight values and one far one in A/C00
  for (std::size_t k = 0; k < 20; ++k) {
    WalkRecord x = r.walks[0];
    x.job = r.walks.size();
    x.walk = "extra-" + std::to_string(k);
    x.EP = 0.03 + static_cast<double>(k % 5) / 1000.0;
    r.walks.push_back(x);
  }
  r.walks[0].EP = 1.0;
  pdr::experiments::compute_statistics(r);
  const auto& s = r.cells[r.find_cell("A", "C00")].of(Metric::kEP);
  REQUIRE(s.removed_walks.size() == 1);
  CHECK(s.removed_walks[0] == r.walks[0].walk);
  CHECK(s.removed_values[0] == 1.0);
  CHECK(s.kept.size() == 29);
}

TEST_CASE("results: merging shards restores the sweep, gaps and overlaps are errors") {
  const auto full = synthetic();
  std::vector<SweepResults> parts(3, full);
  parts[0].provenance.total_jobs = parts[1].provenance.total_jobs = parts[2].provenance.total_jobs = full.walks.size();
  for (std::size_t k = 0; k < 3; ++k) {
    parts[k].walks.clear();
    for (const auto& w : full.walks)
      if (w.job % 3 == k) parts[k].walks.push_back(w);
  }
  const auto merged = pdr::experiments::merge_results(parts);
  REQUIRE(merged.walks.size() == full.walks.size());
  for (std::size_t i = 0; i < full.walks.size(); ++i) CHECK(merged.walks[i].EP == full.walks[i].EP);
  auto gap = parts;
  gap[1].walks.pop_back();
  CHECK_THROWS_AS(pdr::experiments::merge_results(gap), std::invalid_argument);
  auto twice = parts;
  twice[1].walks.push_back(twice[0].walks.front());
  CHECK_THROWS_AS(pdr::experiments::merge_results(twice), std::invalid_argument);
  auto other = parts;
  other[2].provenance.config_hash = "different";
  CHECK_THROWS_AS(pdr::experiments::merge_results(other), std::invalid_argument);
}
