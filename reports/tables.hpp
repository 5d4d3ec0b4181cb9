#pragma once
// Tables III and IV as in the paper (algorithms as rows, configurations as columns, the paper's
// value beside ours), the per-cell statistics and the named Welch comparisons, rendered as
// Markdown (tables.md, stdout) or HTML (index.html) from one description.
#include <optional>
#include <string>
#include <vector>

#include "reports/sweep.hpp"

namespace pdr::reports {

struct TextTable {
  std::string title;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< paragraphs under the table
};

/// Table III (EP) or IV (|ED|): "ours (paper)" per cell, * where the paper's mean lies outside
/// our 95 % confidence interval of the mean (a one-sample t-test at alpha 0.05).
TextTable main_table(const SweepResults& r, Metric m);
/// n, removed outliers, mean, sd, median, IQR, Shapiro-Wilk per cell for both metrics.
TextTable cell_statistics_table(const SweepResults& r, Metric m);
/// The named comparisons (Welch's test, Holm-adjusted p).
TextTable comparisons_table(const SweepResults& r, Metric m);
/// A paragraph on what the run holds: walks, failures (excluded from statistics), outlier rule.
std::string summary_paragraph(const SweepResults& r);

std::string to_markdown(const TextTable& t);
std::string to_html(const TextTable& t);

/// The explicitly named pairs of the config (e.g. the paper's 15IEZ+ZARU@C03 vs @C33), as a list.
std::string pairs_paragraph(const SweepResults& r);

/// The configuration columns whose walks are the paper's kind (simulated, or the prototype's
/// real or emulated walks; not a catalog dataset's column, nor listed files only such as the
/// x-io walks): Tables III and IV are shown over these only.
std::vector<std::string> paper_columns(const SweepResults& r);

/// A walk's figure by name: its ground-truth figures, EP and abs_ED against its true length.
std::optional<double> walk_figure(const WalkRecord& w, const std::string& metric);
/// The datasets the report shows one by one: the catalog datasets, then every column of listed
/// files whose walks have a truth (named as the column, title "listed files").
std::vector<CatalogDataset> report_datasets(const SweepResults& r);
/// The figure a column is summed up by: the owners' first published one, else by its truth
/// (trajectory: ate_2d_m, footsteps: footstep_error_mean_m, closed loop: final_displacement_3d_m,
/// a length: EP); empty when the column has no truth.
std::string headline_metric(const SweepResults& r, const std::string& column);
/// Algorithms x columns (datasets), each column's headline figure, the best in bold, the owners'
/// published figure (a row) or the paper's value (in parentheses) beside ours.
TextTable summary_table(const SweepResults& r);
/// The most named comparisons of one metric, whether tables.md shows their Welch tables
/// (statistics.welch_tables, else at most kWelchTableRows) and, when not, the sentence saying so.
std::size_t welch_rows(const SweepResults& r);
bool welch_tables_shown(const SweepResults& r);
std::string welch_tables_note(const SweepResults& r);

/// Per dataset (report_datasets): our mean of each of its ground-truth figures per algorithm, and the
/// owners' published figures beside ours on the same files.
std::vector<TextTable> catalog_tables(const SweepResults& r, const CatalogDataset& d);
/// The ground-truth figures shown for a kind of truth (the column order of catalog_tables).
std::vector<std::string> field_metrics(const std::string& truth_kind);
/// Our mean of `metric` (walk_figure) for `algorithm` in a column (a dataset), over its walks whose
/// file is in `files` (all walks when empty), and how many walks that is.
std::pair<double, std::size_t> field_mean(const SweepResults& r, const std::string& column,
                                          const std::string& algorithm, const std::string& metric,
                                          const std::vector<std::string>& files = {});
/// Every dataset's field tables (empty when the run has no catalog dataset).
std::string catalog_tables_markdown(const SweepResults& r);

/// Tables III and IV only (what `pdrbench run` prints on stdout); empty when the run holds no
/// walk of the paper's kind.
std::string main_tables_markdown(const SweepResults& r);
/// The whole tables.md.
/// The settings-not-applied notes (Provenance::settings_not_applied) grouped for reading: one
/// line per key and set of algorithms, naming the sources and values ("alignment.seconds: not
/// applied to PYSHOE, XIO (format fgo 1, format xio 2): no such parameter"). A note in another
/// wording is kept as it is.
std::vector<std::string> grouped_setting_notes(const std::vector<std::string>& notes);

std::string tables_markdown(const SweepResults& r);

/// Fixed-point text with `decimals` digits, "-" for NaN.
std::string fixed(double x, int decimals);

}  // namespace pdr::reports
