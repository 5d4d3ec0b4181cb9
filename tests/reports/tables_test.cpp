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
  CHECK_THAT(to_html(TextTable{"<t>", {"h"}, {{"x&y"}}, {}}),
             Catch::Contains("&lt;t&gt;") && Catch::Contains("x&amp;y"));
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
  CHECK_THAT(
      pairs_paragraph(r),
      Catch::Contains("- 9IEZ@C00 vs 9IEZ@C33, EP: 0.03000 vs 0.01000, Welch p = 0.0010, Holm 0.0020: different"));
  r.comparisons[0].p_holm = 0.2;
  CHECK_THAT(pairs_paragraph(r), Catch::Contains("not significantly different"));
}

TEST_CASE("tables: a catalog dataset gets its own table, the owners' per-file figures beside ours on the same files") {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {}}, {"B", "9IEZ+MAD", {}}};
  r.configurations = {"d"};
  CatalogDataset d{"d", "a dataset", "X. Y., \"Title\"", "GitHub x/y", "footsteps", {}};
  d.published.push_back(
      {"footstep_error_mean_m", std::nullopt, {{"a.csv", 1.0}, {"b.csv", 3.0}, {"z.csv", 9.0}}, "theirs", "log"});
  r.catalog_datasets = {d};
  const std::vector<std::pair<std::string, double>> values{{"a.csv", 0.5}, {"b.csv", 1.5}, {"c.csv", 10.0}};
  for (const auto& alg : {"A", "B"})
    for (const auto& [file, v] : values) {
      WalkRecord w;
      w.algorithm = alg;
      w.config = "d";
      w.dataset = "d";
      w.walk = file;
      w.truth = {{"footstep_error_mean_m", std::string(alg) == "A" ? v : 2 * v},
                 {"strides_found", 3},
                 {"strides_expected", 3}};
      r.walks.push_back(w);
    }
  CHECK(paper_columns(r).empty());
  CHECK(main_tables_markdown(r).empty());  // no Tables III and IV for other labs' walks
  const auto t = catalog_tables(r, d);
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

namespace {
/// Two algorithms on the paper's column C00 (EP against a 22.1 m course), on a catalog dataset
/// "d" with a trajectory truth and the owners' ATE, and on a column C33 with no truth at all.
SweepResults summary_fixture() {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {}}, {"B", "9IEZ+MAD", {}}};
  r.configurations = {"C00", "d", "C33"};
  CatalogDataset d{"d", "a dataset", "X. Y., \"Title\"", "GitHub x/y", "trajectory", {}};
  d.published.push_back({"ate_2d_m", 0.5, {}, "theirs", "their paper, Table 2"});
  r.catalog_datasets = {d};
  const auto add = [&](const std::string& alg, const std::string& config, const std::string& dataset, double value) {
    WalkRecord w;
    w.algorithm = alg;
    w.config = config;
    w.dataset = dataset;
    w.walk = "w" + std::to_string(r.walks.size());
    if (config == "C00") w.true_length_m = 22.1, w.EP = value;
    if (config == "d") w.truth_kind = "trajectory", w.truth = {{"ate_2d_m", value}};
    r.walks.push_back(w);
  };
  for (double v : {0.02, 0.04}) add("A", "C00", "real", v), add("B", "C00", "real", v / 2);
  for (double v : {0.3, 0.5}) add("A", "d", "d", v), add("B", "d", "d", v + 0.2);
  add("A", "C33", "files", 0.0), add("B", "C33", "files", 0.0);
  for (const auto& a : r.algorithms)  // the cells the statistics would fill (none needed here)
    for (const auto& c : r.configurations) r.cells.push_back(Cell{a.label, c, 2, 0, {}});
  return r;
}
}  // namespace

TEST_CASE(
    "tables: the summary puts each dataset's headline figure per algorithm, the best in bold, the owners' beside") {
  const auto r = summary_fixture();
  CHECK(headline_metric(r, "C00") == "EP");
  CHECK(headline_metric(r, "d") == "ate_2d_m");  // the owners' published figure
  CHECK(headline_metric(r, "C33").empty());
  const auto t = summary_table(r);
  CHECK(t.header == std::vector<std::string>{"algorithm", "C00 EP", "d ate_2d_m"});
  REQUIRE(t.rows.size() == 3);
  // A's EP mean 0.03 beside the paper's Table III 9IEZ C00 (0.02477); B is lower and marked.
  CHECK(t.rows[0] == std::vector<std::string>{"A", "0.03000 (0.02477)", "**0.4000**"});
  CHECK_THAT(t.rows[1][1], Catch::StartsWith("**0.01500** ("));
  CHECK(t.rows[1][2] == "0.6000");
  CHECK(t.rows[2] == std::vector<std::string>{"owners' published", "-", "0.5000"});
  const auto notes = to_markdown(t);
  CHECK_THAT(notes, Catch::Contains("C33: no ground truth") && Catch::Contains("d: the owners' ate_2d_m by theirs"));
  CHECK_THAT(to_html(t), Catch::Contains("<td><b>0.4000</b></td>"));
  // A configuration column's EP is its cell's mean after outlier removal once the statistics ran.
  auto with_cells = r;
  with_cells.cells[with_cells.find_cell("A", "C00")].metric[metric_index(Metric::kEP)].summary =
      pdr::stats::describe(std::vector<double>{0.02, 0.02});
  CHECK(summary_table(with_cells).rows[0][1] == "0.02000 (0.02477)");
  CHECK_THAT(to_markdown(summary_table(with_cells)), Catch::Contains("after outlier removal"));
  // tables.md opens with it, before the per-dataset tables.
  const auto md = tables_markdown(r);
  const auto summary = md.find("### Summary"), table3 = md.find("Table III"), per_d = md.find("### d: a dataset");
  REQUIRE(summary != std::string::npos);
  CHECK(summary < table3);
  CHECK(table3 < per_d);
}

TEST_CASE("tables: the Welch tables follow the means and are left out past kWelchTableRows unless asked for") {
  auto r = cell(0.03);
  const auto with_tests = [&](std::size_t n) {
    r.comparisons.clear();
    for (std::size_t i = 0; i < n; ++i) {
      PairTest t;
      t.note = "fewer than 2 walks";
      r.comparisons.push_back(t);
    }
    return tables_markdown(r);
  };
  const auto small = with_tests(kWelchTableRows);
  const auto welch = small.find("Welch's t-tests on EP"), means = small.find("Per-cell statistics of |ED|");
  REQUIRE(welch != std::string::npos);
  CHECK(means < welch);
  const auto big = with_tests(kWelchTableRows + 1);
  CHECK_THAT(big, !Catch::Contains("Welch's t-tests on EP"));
  CHECK_THAT(big, Catch::Contains(std::to_string(kWelchTableRows + 1) + " named comparisons per metric, more than " +
                                  std::to_string(kWelchTableRows)) &&
                      Catch::Contains("statistics.welch_tables: true"));
  r.statistics.welch_tables = true;
  CHECK_THAT(with_tests(kWelchTableRows + 1), Catch::Contains("Welch's t-tests on EP"));
  r.statistics.welch_tables = false;
  CHECK_THAT(with_tests(1),
             !Catch::Contains("Welch's t-tests on EP") && Catch::Contains("statistics.welch_tables: false"));
}

TEST_CASE("tables: the settings no algorithm applied are listed before the tables") {
  auto r = cell(0.03);
  CHECK_THAT(tables_markdown(r), !Catch::Contains("Settings not applied"));
  r.provenance.settings_not_applied = {"format xio: alignment.seconds = 2 not applied: XIO has no such parameter"};
  const auto md = tables_markdown(r);
  const auto at = md.find("- alignment.seconds: not applied to XIO (format xio 2): no such parameter");
  REQUIRE(at != std::string::npos);
  CHECK(at < md.find("### Summary"));
}

TEST_CASE("tables: setting notes grouped by key and by the algorithms that lack it") {
  const std::vector<std::string> notes{"format fgo: alignment.seconds = 1 not applied: PYSHOE has no such parameter",
                                       "format fgo: alignment.seconds = 1 not applied: XIO has no such parameter",
                                       "format xio: alignment.seconds = 2 not applied: PYSHOE has no such parameter",
                                       "format xio: alignment.seconds = 2 not applied: XIO has no such parameter",
                                       "format xio: stance.window_s = 0.1 not applied: XIO has no such parameter",
                                       "parameter file p.yaml:3: gravity = 9.8 not applied: XIO has no such parameter",
                                       "something else"};
  CHECK(grouped_setting_notes(notes) ==
        std::vector<std::string>{
            "something else",
            "alignment.seconds: not applied to PYSHOE, XIO (format fgo 1; format xio 2): no such parameter",
            "gravity: not applied to XIO (parameter file p.yaml:3 9.8): no such parameter",
            "stance.window_s: not applied to XIO (format xio 0.1): no such parameter"});
}
