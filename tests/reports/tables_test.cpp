#include "reports/tables.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "stats/descriptive.hpp"

using namespace pdr::reports;

namespace {
/// 9IEZ on C00 with 10 walks around `mean` (sd ~ 0.003).
SweepResults cell(double mean) {
  SweepResults r;
  r.algorithms = {{"9IEZ", "9IEZ", {}}};
  r.configurations = {"C00"};
  for (std::size_t k = 0; k < 10; ++k) {
    WalkRecord w;
    w.job = k;
    w.algorithm = w.algorithm_id = "9IEZ";
    w.config = "C00";
    w.walk = "w" + std::to_string(k);
    w.EP = mean + (static_cast<double>(k) - 4.5) * 0.001;
    w.ED = 0.21927;
    r.walks.push_back(w);
  }
  Cell c;
  c.algorithm = "9IEZ";
  c.config = "C00";
  c.n_walks = 10;
  for (Metric m : kMetrics) {
    auto& s = c.metric[metric_index(m)];
    for (const auto& w : r.walks) s.kept.push_back(*metric_of(w, m));
    s.n_valid = s.kept.size();
    s.summary = pdr::stats::describe(s.kept);
  }
  r.cells.push_back(c);
  return r;
}
}  // namespace

TEST_CASE("tables: the paper's value beside ours, flagged when outside our 95 % CI") {
  const auto near = to_markdown(main_table(cell(0.02477), Metric::kEP));
  CHECK_THAT(near, Catch::Contains("| 9IEZ | 0.02477 (0.02477) |"));
  const auto far = to_markdown(main_table(cell(0.05), Metric::kEP));
  CHECK_THAT(far, Catch::Contains("| 9IEZ | 0.05000 (0.02477) * |"));
  CHECK_THAT(far, Catch::Contains("1 of 1 cells"));
}

TEST_CASE("tables: a parameter variant has no paper value") {
  auto r = cell(0.03);
  r.algorithms[0].parameters = {{"stance.gyro_threshold", "0.3"}};
  CHECK_THAT(to_markdown(main_table(r, Metric::kEP)), Catch::Contains("| 9IEZ | 0.03000 |"));
}

TEST_CASE("tables: per-cell statistics and markdown escaping") {
  const auto md = tables_markdown(cell(0.03));
  CHECK_THAT(md, Catch::Contains("Table III") && Catch::Contains("Table IV") && Catch::Contains("| 10/10 |"));
  TextTable t{"t", {"a|b"}, {{"x"}}, {}};
  CHECK_THAT(to_markdown(t), Catch::Contains("a\\|b"));
  CHECK_THAT(to_html(TextTable{"<t>", {"h"}, {{"x&y"}}, {}}), Catch::Contains("&lt;t&gt;") && Catch::Contains("x&amp;y"));
}

TEST_CASE("tables: the config's named pairs are listed with their verdict") {
  auto r = cell(0.03);
  r.cells.push_back(r.cells[0]);
  r.cells[1].config = "C33";
  r.configurations.push_back("C33");
  r.statistics.comparison_pairs = {{"9IEZ@C00", "9IEZ@C33"}};
  PairTest t;
  t.a = 0;
  t.b = 1;
  t.welch = pdr::stats::WelchResult{};
  t.welch->mean_a = 0.03;
  t.welch->mean_b = 0.01;
  t.welch->p = 0.001;
  t.p_holm = 0.002;
  r.comparisons.push_back(t);
  CHECK_THAT(pairs_paragraph(r), Catch::Contains("- 9IEZ@C00 vs 9IEZ@C33, EP: 0.03000 vs 0.01000, Welch p = 0.0010, Holm 0.0020: different"));
  r.comparisons[0].p_holm = 0.2;
  CHECK_THAT(pairs_paragraph(r), Catch::Contains("not significantly different"));
}

TEST_CASE("tables: a catalog dataset gets its own table, the owners' per-file figures beside ours on the same files") {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {}}, {"B", "9IEZ+MAD", {}}};
  r.configurations = {"d"};
  FieldDataset d{"d", "a dataset", "X. Y., \"Title\"", "GitHub x/y", "footsteps", {}};
  d.published.push_back({"footstep_error_mean_m", std::nullopt, {{"a.csv", 1.0}, {"b.csv", 3.0}, {"z.csv", 9.0}}, "theirs", "log"});
  r.field_datasets = {d};
  const std::vector<std::pair<std::string, double>> values{{"a.csv", 0.5}, {"b.csv", 1.5}, {"c.csv", 10.0}};
  for (const auto& alg : {"A", "B"})
    for (const auto& [file, v] : values) {
      WalkRecord w;
      w.algorithm = alg;
      w.config = "d";
      w.dataset = "d";
      w.walk = file;
      w.truth = {{"footstep_error_mean_m", std::string(alg) == "A" ? v : 2 * v}, {"strides_found", 3}, {"strides_expected", 3}};
      r.walks.push_back(w);
    }
  CHECK(paper_columns(r).empty());
  CHECK(main_tables_markdown(r).empty());  // no Tables III and IV for other labs' walks
  const auto t = field_tables(r, d);
  REQUIRE(t.size() == 2);
  CHECK(t[0].rows[0][2] == "4.0000");  // A over all three walks
  CHECK(t[0].rows[0].back() == "3/3");
  // Against the owners: their mean over the files this run has (a, b: 2.0), ours on those (1.0).
  REQUIRE(t[1].rows.size() == 1);
  CHECK(t[1].rows[0][2] == "2 files");
  CHECK(t[1].rows[0][3] == "2.0000");
  CHECK(t[1].rows[0][4] == "1.0000");
  CHECK(t[1].rows[0][5] == "2.0000");
  CHECK_THAT(t[1].rows[0][6], Catch::Contains("A 1.0000 (at or below the owners')"));
  CHECK_THAT(tables_markdown(r), Catch::Contains("# ") && !Catch::Contains("Tables III and IV"));
}

TEST_CASE("tables: tables.md holds the ARMSE table of a trajectory-truth sweep, and no ARMSE section otherwise") {
  auto r = cell(0.03);
  CHECK_THAT(tables_markdown(r), !Catch::Contains("ARMSE"));
  for (auto& w : r.walks) w.armse_2d_m = w.armse_3d_m = 0.05;
  CHECK_THAT(tables_markdown(r), Catch::Contains("## ARMSE against the trajectory truth") &&
                                     Catch::Contains("| 9IEZ | - | 10 | 0 | 50.0 | 50.0 | 50.0 | 50.0 |"));
}
