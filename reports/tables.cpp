#include "reports/tables.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <tuple>
#include <utility>

#include "reports/armse_tables.hpp"
#include "reports/paper_tables.hpp"

namespace pdr::reports {

namespace {

std::string escape_html(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string escape_md(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

/// True when `value` lies outside the 95 % t confidence interval of the cell's mean.
bool outside_ci(const stats::Descriptive& d, double value) {
  if (d.n < 2 || !(d.sd > 0.0)) return false;
  const boost::math::students_t t(static_cast<double>(d.n - 1));
  const double half =
      boost::math::quantile(boost::math::complement(t, 0.025)) * d.sd / std::sqrt(static_cast<double>(d.n));
  return std::abs(d.mean - value) > half;
}

std::string p_text(double p) {
  char buf[32];
  if (p < 1e-4)
    std::snprintf(buf, sizeof buf, "%.1e", p);
  else
    std::snprintf(buf, sizeof buf, "%.4f", p);
  return buf;
}

}  // namespace

std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::vector<std::string> paper_columns(const SweepResults& r) {
  std::vector<std::string> out;
  for (const auto& c : r.configurations) {
    // Not a catalog dataset's column, nor one of listed files only (e.g. the x-io walks).
    const bool field = std::any_of(r.catalog_datasets.begin(), r.catalog_datasets.end(),
                                   [&](const CatalogDataset& d) { return d.name == c; });
    const bool files_only = std::all_of(r.walks.begin(), r.walks.end(),
                                        [&](const WalkRecord& w) { return w.config != c || w.dataset == "files"; });
    if (!field && !files_only) out.push_back(c);
  }
  return out;
}

std::vector<std::string> field_metrics(const std::string& kind) {
  if (kind == "trajectory")
    return {"armse_2d_m",      "armse_3d_m", "ate_2d_m", "ate_3d_m", "h_err_mean_m", "h_err_start_aligned_m",
            "max_dist_error_m"};
  if (kind == "footsteps") return {"footstep_error_mean_m", "footstep_error_rms_m", "footstep_error_last_m"};
  if (kind == "closed_loop") return {"final_displacement_2d_m", "final_displacement_3d_m"};
  if (kind == "length") return {"EP", "abs_ED"};
  return {};
}

namespace {
/// The file a walk id names ("imu_sample.csv#left" -> "imu_sample.csv").
std::string walk_file(const std::string& walk) { return walk.substr(0, walk.find('#')); }

/// The kind of truth of a column's walks: the first that names one, "length" when they only have
/// a true length, "none" otherwise.
std::string column_truth_kind(const SweepResults& r, const std::string& column) {
  bool length = false;
  for (const auto& w : r.walks) {
    if (w.config != column) continue;
    if (!w.truth_kind.empty() && w.truth_kind != "none") return w.truth_kind;
    length = length || w.true_length_m > 0.0;
  }
  return length ? "length" : "none";
}

bool is_catalog(const SweepResults& r, const std::string& column) {
  return std::any_of(r.catalog_datasets.begin(), r.catalog_datasets.end(),
                     [&](const CatalogDataset& d) { return d.name == column; });
}

/// An owners' figure over the files of the run (per file: their mean over the files present),
/// and those files (empty: the figure is for the whole dataset).
std::pair<double, std::vector<std::string>> owners_figure(const SweepResults& r, const CatalogDataset& d,
                                                          const PublishedFigure& f) {
  if (f.value) return {*f.value, {}};
  std::vector<std::string> files;
  double sum = 0.0;
  for (const auto& [file, v] : f.per_file) {
    const bool present = std::any_of(r.walks.begin(), r.walks.end(), [&, &name = file](const WalkRecord& w) {
      return w.config == d.name && walk_file(w.walk) == name;
    });
    if (!present) continue;
    files.push_back(file);
    sum += v;
  }
  return {files.empty() ? std::nan("") : sum / static_cast<double>(files.size()), files};
}

/// Decimals a figure is printed with: EP and |ED| as Tables III and IV, metres to 0.1 mm.
int decimals_of(const std::string& metric) { return metric == "EP" || metric == "abs_ED" ? 5 : 4; }
}  // namespace

std::optional<double> walk_figure(const WalkRecord& w, const std::string& metric) {
  if (const auto v = w.truth_value(metric)) return v;
  // EP and ED (eqs. 30-31) are kept in their own fields, against the walk's true length.
  if (metric == "EP") return metric_of(w, Metric::kEP);
  if (metric == "abs_ED") return metric_of(w, Metric::kAbsED);
  return std::nullopt;
}

std::pair<double, std::size_t> field_mean(const SweepResults& r, const std::string& column,
                                          const std::string& algorithm, const std::string& metric,
                                          const std::vector<std::string>& files) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& w : r.walks) {
    if (w.config != column || w.algorithm != algorithm || !w.ok()) continue;
    if (!files.empty() && std::find(files.begin(), files.end(), walk_file(w.walk)) == files.end()) continue;
    const auto v = walk_figure(w, metric);
    if (!v || !std::isfinite(*v)) continue;
    sum += *v;
    ++n;
  }
  return {n > 0 ? sum / static_cast<double>(n) : std::nan(""), n};
}

std::vector<CatalogDataset> report_datasets(const SweepResults& r) {
  std::vector<CatalogDataset> out = r.catalog_datasets;
  const auto paper = paper_columns(r);
  for (const auto& c : r.configurations) {
    if (is_catalog(r, c) || std::find(paper.begin(), paper.end(), c) != paper.end()) continue;
    const auto kind = column_truth_kind(r, c);
    if (kind == "none") continue;
    CatalogDataset d;
    d.name = c;
    d.title = "listed files";
    d.truth_kind = kind;
    out.push_back(std::move(d));
  }
  return out;
}

std::string headline_metric(const SweepResults& r, const std::string& column) {
  for (const auto& d : r.catalog_datasets)
    if (d.name == column && !d.published.empty()) return d.published.front().metric;
  const auto kind = column_truth_kind(r, column);
  if (kind == "trajectory") return "ate_2d_m";
  if (kind == "footsteps") return "footstep_error_mean_m";
  if (kind == "closed_loop") return "final_displacement_3d_m";
  if (kind == "length") return "EP";
  return "";
}

TextTable summary_table(const SweepResults& r) {
  TextTable t;
  t.title = "Summary: each dataset's headline figure, mean over walks (lower is better; best in bold)";
  t.header = {"algorithm"};
  struct Column {
    std::string name, metric;
    const CatalogDataset* catalog = nullptr;
    const PublishedFigure* owners = nullptr;
    std::vector<std::string> files;  ///< the owners' files (empty: all walks)
    double owners_value = std::nan("");
  };
  std::vector<Column> columns;
  for (const auto& c : r.configurations) {
    Column col;
    col.name = c;
    col.metric = headline_metric(r, c);
    if (col.metric.empty()) {
      t.notes.push_back(c + ": no ground truth and no true length, so no figure.");
      continue;
    }
    for (const auto& d : r.catalog_datasets)
      if (d.name == c) {
        col.catalog = &d;
        for (const auto& f : d.published)
          if (f.metric == col.metric) {
            col.owners = &f;
            std::tie(col.owners_value, col.files) = owners_figure(r, d, f);
            break;
          }
      }
    t.header.push_back(c + " " + col.metric);
    columns.push_back(std::move(col));
  }
  std::vector<std::vector<double>> ours(r.algorithms.size(), std::vector<double>(columns.size(), std::nan("")));
  bool from_cells = false;
  for (std::size_t a = 0; a < r.algorithms.size(); ++a)
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const auto& col = columns[k];
      ours[a][k] = field_mean(r, col.name, r.algorithms[a].label, col.metric, col.files).first;
      // EP and |ED| outside a catalog dataset: the cell's mean after outlier removal, as Tables III and IV.
      if (col.catalog || (col.metric != "EP" && col.metric != "abs_ED")) continue;
      const auto i = r.find_cell(r.algorithms[a].label, col.name);
      if (i == r.cells.size()) continue;
      const auto& stats = r.cells[i].of(col.metric == "EP" ? Metric::kEP : Metric::kAbsED);
      if (stats.summary) ours[a][k] = stats.summary->mean, from_cells = true;
    }
  bool paper_values = false;
  for (std::size_t a = 0; a < r.algorithms.size(); ++a) {
    const auto& alg = r.algorithms[a];
    std::vector<std::string> row{alg.label};
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const auto& col = columns[k];
      const double v = ours[a][k];
      bool best = std::isfinite(v);
      for (std::size_t b = 0; b < r.algorithms.size(); ++b) best = best && !(ours[b][k] < v);
      std::string text = fixed(v, decimals_of(col.metric));
      if (best) text = "**" + text + "**";
      // The paper's value belongs to the default parameters of the algorithm id (Tables III, IV).
      if (!col.catalog && (col.metric == "EP" || col.metric == "abs_ED") && alg.parameters.empty())
        if (const auto p = paper_tables().lookup(col.metric == "EP", alg.id, col.name)) {
          text += " (" + fixed(*p, 5) + ")";
          paper_values = true;
        }
      row.push_back(text);
    }
    t.rows.push_back(std::move(row));
  }
  std::vector<std::string> owners_row{"owners' published"};
  bool any_owners = false;
  for (const auto& col : columns) {
    owners_row.push_back(col.owners ? fixed(col.owners_value, decimals_of(col.metric)) : "-");
    if (!col.owners) continue;
    any_owners = true;
    t.notes.push_back(col.name + ": the owners' " + col.metric + " by " + col.owners->method + " (" +
                      col.owners->source + ")" +
                      (col.files.empty() ? ""
                                         : ", over the " + std::to_string(col.files.size()) +
                                               " files of theirs this run holds; ours over the same files") +
                      ".");
  }
  if (any_owners) t.rows.push_back(std::move(owners_row));
  if (from_cells)
    t.notes.push_back("EP and |ED| of the configuration columns after outlier removal, as in the per-cell statistics.");
  if (paper_values) t.notes.push_back("In parentheses: the paper's Table III or IV value for the same cell.");
  return t;
}

std::vector<TextTable> catalog_tables(const SweepResults& r, const CatalogDataset& d) {
  std::vector<std::string> metrics;
  for (const auto& m : field_metrics(d.truth_kind)) {  // only the figures some walk has
    const bool any = std::any_of(r.walks.begin(), r.walks.end(),
                                 [&](const WalkRecord& w) { return w.config == d.name && walk_figure(w, m); });
    if (any) metrics.push_back(m);
  }
  TextTable ours;
  ours.title = d.name + ": " + d.title + " (ground truth: " + d.truth_kind + "; mean over walks)";
  ours.header = {"algorithm", "walks ok"};
  for (const auto& m : metrics) ours.header.push_back(m);
  if (d.truth_kind == "footsteps") ours.header.push_back("every stride found");
  for (const auto& a : r.algorithms) {
    std::size_t total = 0, ok = 0, all_found = 0;
    for (const auto& w : r.walks)
      if (w.config == d.name && w.algorithm == a.label) {
        ++total;
        ok += w.ok();
        const auto found = w.truth_value("strides_found"), expected = w.truth_value("strides_expected");
        all_found += w.ok() && found && expected && *found == *expected;
      }
    std::vector<std::string> row{a.label, std::to_string(ok) + "/" + std::to_string(total)};
    for (const auto& m : metrics) row.push_back(fixed(field_mean(r, d.name, a.label, m).first, 4));
    if (d.truth_kind == "footsteps") row.push_back(std::to_string(all_found) + "/" + std::to_string(ok));
    ours.rows.push_back(std::move(row));
  }
  if (d.truth_kind == "trajectory")
    ours.notes.push_back(
        "ate_2d_m, ate_3d_m and h_err_mean_m are taken after the least-squares rotation about z and "
        "translation (no scale); armse_* and h_err_start_aligned_m after PyShoe's alignment (start on "
        "start, heading matched where the estimate is 0.8 m from it); max_dist_error_m needs no "
        "alignment. Owners who start their filter from the true position and heading score a harder "
        "test than a least-squares fit.");
  if (!d.citation.empty()) ours.notes.push_back("Dataset: " + d.citation + ". Public origin: " + d.origin + ".");
  std::vector<TextTable> out{ours};
  if (d.published.empty()) return out;
  TextTable vs;
  vs.title = d.name + ": the owners' published figures beside ours (same files)";
  vs.header = {"figure", "owners' method", "walks", "owners"};
  for (const auto& a : r.algorithms) vs.header.push_back(a.label);
  vs.header.push_back("best of ours");
  for (const auto& f : d.published) {
    const auto [owners, files] = owners_figure(r, d, f);
    std::vector<std::string> row{f.metric, f.method, files.empty() ? "all" : std::to_string(files.size()) + " files",
                                 fixed(owners, 4)};
    std::string best;
    double best_v = std::numeric_limits<double>::infinity();
    for (const auto& a : r.algorithms) {
      const auto [v, n] = field_mean(r, d.name, a.label, f.metric, files);
      row.push_back(n > 0 ? fixed(v, 4) : "-");
      if (n > 0 && v < best_v) best_v = v, best = a.label;
    }
    row.push_back(best.empty() ? "-"
                               : best + " " + fixed(best_v, 4) +
                                     (best_v <= owners ? " (at or below the owners')" : " (above the owners')"));
    vs.rows.push_back(std::move(row));
    vs.notes.push_back(f.metric + ", " + f.method + ": " + f.source + ".");
  }
  if (d.truth_kind == "footsteps")
    vs.notes.push_back(
        "Ours is averaged over the same walks whether or not every stride was found (the owners scored a "
        "walk only when their detector found every stride); a missed or extra stance shifts the later strides.");
  out.push_back(std::move(vs));
  return out;
}

std::string catalog_tables_markdown(const SweepResults& r) {
  std::string s;
  for (const auto& d : report_datasets(r))
    for (const auto& t : catalog_tables(r, d)) s += to_markdown(t);
  return s;
}

TextTable main_table(const SweepResults& r, Metric m) {
  const bool ep = m == Metric::kEP;
  TextTable t;
  t.title = ep ? "Table III: mean positioning error EP (ours, paper in parentheses)"
               : "Table IV: mean accumulated distance error |ED| (ours, paper in parentheses)";
  t.header.push_back("algorithm");
  const auto columns = paper_columns(r);
  for (const auto& c : columns) t.header.push_back(c);
  std::size_t flagged = 0, compared = 0;
  for (const auto& a : r.algorithms) {
    std::vector<std::string> row{a.label};
    for (const auto& conf : columns) {
      const auto i = r.find_cell(a.label, conf);
      const auto& s = r.cells[i].of(m);
      std::string text = s.summary ? fixed(s.summary->mean, 5) : "-";
      // The paper's value belongs to the default parameters of the algorithm id.
      const auto paper = a.parameters.empty() ? paper_tables().lookup(ep, a.id, conf) : std::nullopt;
      if (paper) {
        text += " (" + fixed(*paper, 5) + ")";
        if (s.summary) {
          ++compared;
          if (outside_ci(*s.summary, *paper)) {
            text += " *";
            ++flagged;
          }
        }
      }
      row.push_back(text);
    }
    t.rows.push_back(std::move(row));
  }
  if (compared > 0) {
    t.notes.push_back(
        "* the paper's mean lies outside our 95 % confidence interval of the mean (one-sample t, alpha 0.05): " +
        std::to_string(flagged) + " of " + std::to_string(compared) + " cells.");
    t.notes.push_back("Paper values: " + paper_tables().source + ".");
  }
  return t;
}

TextTable cell_statistics_table(const SweepResults& r, Metric m) {
  TextTable t;
  t.title = std::string("Per-cell statistics of ") + metric_title(m) + " (after outlier removal)";
  t.header = {"algorithm", "config", "n", "failed", "removed", "mean", "sd", "median", "IQR", "Shapiro-Wilk W", "p"};
  for (const auto& c : r.cells) {
    const auto& s = c.of(m);
    std::string removed;
    for (std::size_t i = 0; i < s.removed_walks.size(); ++i) {
      if (i > 0) removed += "; ";
      removed += s.removed_walks[i];
      removed += " = ";
      removed += fixed(s.removed_values[i], 5);
    }
    const auto d = s.summary.value_or(stats::Descriptive{});
    const double nan = std::nan("");
    t.rows.push_back({c.algorithm, c.config, std::to_string(s.kept.size()) + "/" + std::to_string(s.n_valid),
                      std::to_string(c.n_failed), removed.empty() ? "0" : removed, s.summary ? fixed(d.mean, 5) : "-",
                      s.summary ? fixed(d.sd, 5) : "-", s.summary ? fixed(d.median, 5) : "-",
                      s.summary ? fixed(d.iqr, 5) : "-", s.sw_W ? fixed(*s.sw_W, 4) : s.sw_note,
                      s.sw_p ? p_text(*s.sw_p) : fixed(nan, 0)});
  }
  t.notes.push_back("n = walks kept / successful walks; failed walks are excluded from all statistics.");
  return t;
}

TextTable comparisons_table(const SweepResults& r, Metric m) {
  TextTable t;
  t.title = std::string("Welch's t-tests on ") + metric_title(m) + " (named comparisons)";
  t.header = {"a", "b", "mean a", "mean b", "t", "df", "p", "p (Holm)", "significant"};
  std::size_t sig = 0, n = 0;
  for (const auto& c : r.comparisons) {
    if (c.metric != m) continue;
    const auto& a = r.cells[c.a];
    const auto& b = r.cells[c.b];
    std::vector<std::string> row{a.algorithm + " " + a.config, b.algorithm + " " + b.config};
    if (c.welch) {
      const auto& w = *c.welch;
      const bool s = c.p_holm && *c.p_holm < r.statistics.alpha;
      sig += s;
      ++n;
      row.insert(row.end(), {fixed(w.mean_a, 5), fixed(w.mean_b, 5), fixed(w.t, 3), fixed(w.df, 1), p_text(w.p),
                             c.p_holm ? p_text(*c.p_holm) : "-", s ? "yes" : "no"});
    } else {
      row.insert(row.end(), {"-", "-", "-", "-", c.note, "-", "-"});
    }
    t.rows.push_back(std::move(row));
  }
  t.notes.push_back(std::to_string(sig) + " of " + std::to_string(n) + " comparisons significant at alpha " +
                    fixed(r.statistics.alpha, 3) + " after Holm's correction within " + metric_title(m) + ".");
  return t;
}

std::string summary_paragraph(const SweepResults& r) {
  const auto failed = r.failed();
  std::string s = std::to_string(r.walks.size()) + " walk runs (" + std::to_string(r.algorithms.size()) +
                  " algorithms x " + std::to_string(r.configurations.size()) + " configurations); " +
                  std::to_string(failed) + " failed and excluded from the statistics";
  if (failed > 0) {
    s += " (";
    std::size_t shown = 0;
    for (const auto& w : r.walks)
      if (!w.ok() && shown++ < 5) {
        if (shown > 1) s += "; ";
        s += w.algorithm + " on " + w.walk + ": " + w.failure;
      }
    s += shown > 5 ? "; ...)" : ")";
  }
  s += ". Outliers: " + r.statistics.outlier_rule + " with k = " + fixed(r.statistics.outlier_k, 1) +
       ", one pass per cell and metric.";
  return s;
}

std::string to_markdown(const TextTable& t) {
  const auto cells = [](std::string& s, const std::vector<std::string>& row) {
    s += '|';
    for (const auto& c : row) {
      s += ' ';
      s += escape_md(c);
      s += " |";
    }
    s += '\n';
  };
  std::string s = "### " + t.title + "\n\n";
  cells(s, t.header);
  s += '|';
  for (std::size_t i = 0; i < t.header.size(); ++i) s += i == 0 ? "---|" : "---:|";
  s += '\n';
  for (const auto& row : t.rows) cells(s, row);
  for (const auto& n : t.notes) {
    s += '\n';
    s += n;
    s += '\n';
  }
  return s + "\n";
}

std::string to_html(const TextTable& t) {
  std::string s = "<h3>" + escape_html(t.title) + "</h3>\n<table>\n<tr>";
  for (const auto& h : t.header) s += "<th>" + escape_html(h) + "</th>";
  s += "</tr>\n";
  for (const auto& row : t.rows) {
    s += "<tr>";
    for (const auto& c : row) {
      // A cell marked best in Markdown ("**x**", maybe with a value after) is bold here too.
      const auto end = c.rfind("**");
      if (c.rfind("**", 0) == 0 && end != std::string::npos && end > 1)
        s += "<td><b>" + escape_html(c.substr(2, end - 2)) + "</b>" + escape_html(c.substr(end + 2)) + "</td>";
      else
        s += "<td>" + escape_html(c) + "</td>";
    }
    s += "</tr>\n";
  }
  s += "</table>\n";
  for (const auto& n : t.notes) s += "<p class=\"note\">" + escape_html(n) + "</p>\n";
  return s;
}

std::string main_tables_markdown(const SweepResults& r) {
  if (paper_columns(r).empty()) return "";
  return to_markdown(main_table(r, Metric::kEP)) + to_markdown(main_table(r, Metric::kAbsED));
}

std::string pairs_paragraph(const SweepResults& r) {
  std::string s;
  for (const auto& [sa, sb] : r.statistics.comparison_pairs) {
    for (const auto& t : r.comparisons) {
      const auto name = [&](std::size_t i) { return r.cells[i].algorithm + "@" + r.cells[i].config; };
      if (!((name(t.a) == sa && name(t.b) == sb) || (name(t.a) == sb && name(t.b) == sa))) continue;
      s += "- " + sa + " vs " + sb + ", " + metric_title(t.metric) + ": ";
      if (!t.welch) {
        s += "not computed (" + t.note + ")\n";
        continue;
      }
      const bool sig = t.p_holm && *t.p_holm < r.statistics.alpha;
      s += fixed(t.welch->mean_a, 5) + " vs " + fixed(t.welch->mean_b, 5) + ", Welch p = " + p_text(t.welch->p) +
           (t.p_holm ? ", Holm " + p_text(*t.p_holm) : "") + (sig ? ": different" : ": not significantly different") +
           " at alpha " + fixed(r.statistics.alpha, 3) + "\n";
    }
  }
  return s.empty() ? s : "### Named pairs\n\n" + s + "\n";
}

std::size_t welch_rows(const SweepResults& r) {
  std::size_t most = 0;
  for (Metric m : kMetrics)
    most = std::max<std::size_t>(
        most, static_cast<std::size_t>(std::count_if(r.comparisons.begin(), r.comparisons.end(),
                                                     [&](const PairTest& t) { return t.metric == m; })));
  return most;
}

bool welch_tables_shown(const SweepResults& r) {
  return r.statistics.welch_tables.value_or(welch_rows(r) <= kWelchTableRows);
}

std::string welch_tables_note(const SweepResults& r) {
  const auto n = welch_rows(r);
  if (r.statistics.welch_tables.has_value())
    return *r.statistics.welch_tables
               ? ""
               : "The Welch tables are off (statistics.welch_tables: false); results.json holds all " +
                     std::to_string(2 * n) + " named comparisons.";
  if (n <= kWelchTableRows) return "";
  return "The Welch tables are left out: " + std::to_string(n) + " named comparisons per metric, more than " +
         std::to_string(kWelchTableRows) +
         ". Set statistics.welch_tables: true in the config to print them; results.json "
         "holds them all.";
}

std::vector<std::string> grouped_setting_notes(const std::vector<std::string>& notes) {
  // "<source>: <key> = <value> not applied: <ALGORITHM> has no such parameter" (apply_format_settings)
  static const std::regex note(R"(^(.+): (\S+) = (.+) not applied: (\S+) has no such parameter$)");
  std::map<std::string, std::map<std::string, std::set<std::string>>> sources;  // key -> source -> algorithms
  std::vector<std::string> out;
  for (const auto& n : notes) {
    std::smatch m;
    if (!std::regex_match(n, m, note)) {
      out.push_back(n);
      continue;
    }
    sources[m[2].str()][m[1].str() + " " + m[3].str()].insert(m[4].str());
  }
  for (const auto& [key, by_source] : sources) {
    std::map<std::set<std::string>, std::vector<std::string>> by_algorithms;  // the same algorithms: one line
    for (const auto& [source, algorithms] : by_source) by_algorithms[algorithms].push_back(source);
    for (const auto& [algorithms, from] : by_algorithms) {
      std::string line = key + ": not applied to ";
      std::string sep;
      for (const auto& a : algorithms) line += std::exchange(sep, ", ") + a;
      line += " (";
      sep.clear();
      for (const auto& f : from) line += std::exchange(sep, "; ") + f;
      out.push_back(line + "): no such parameter");
    }
  }
  return out;
}

std::string tables_markdown(const SweepResults& r) {
  const bool paper = !paper_columns(r).empty();
  std::string s = "# " + r.provenance.config_name + (paper ? ": Tables III and IV" : ": results") + "\n\n" +
                  summary_paragraph(r) + "\n\n";
  if (const auto& notes = r.provenance.settings_not_applied; !notes.empty()) {
    s += "Settings not applied (the algorithms named have no such parameter and ran without it; each note in "
         "results.json):\n\n";
    for (const auto& n : grouped_setting_notes(notes)) s += "- " + n + "\n";
    s += "\n";
  }
  s += to_markdown(summary_table(r));
  s += main_tables_markdown(r);
  s += catalog_tables_markdown(r);
  s += armse_table_markdown(r) + grid_best_markdown(r);  // also alone in armse.md
  for (Metric m : kMetrics) s += to_markdown(cell_statistics_table(r, m));
  s += pairs_paragraph(r);
  if (welch_tables_shown(r))
    for (Metric m : kMetrics) s += to_markdown(comparisons_table(r, m));
  if (const auto note = welch_tables_note(r); !note.empty()) s += note + "\n";
  return s;
}

}  // namespace pdr::reports
