#include "reports/outputs.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "reports/atomic_file.hpp"
#include "reports/figures.hpp"
#include "reports/results_json.hpp"
#include "reports/tables.hpp"
#include "reports/walks_csv.hpp"
#include "reports/armse_tables.hpp"

namespace pdr::reports {

namespace fs = std::filesystem;

std::string index_html(const SweepResults& r, const std::vector<Figure>& figures) {
  std::string s =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + r.provenance.config_name +
      ": pdrbench results</title>\n<style>body{font-family:Helvetica,Arial,sans-serif;margin:2em;max-width:1300px}"
      "table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right;"
      "font-size:13px}td:first-child,th:first-child{text-align:left}.note{font-size:13px;color:#333}"
      "figure{display:inline-block;margin:1em 1em 1em 0;vertical-align:top}figcaption{font-size:13px;max-width:700px}"
      "img{max-width:100%;border:1px solid #ddd}</style></head><body>\n<h1>" +
      r.provenance.config_name + (paper_columns(r).empty() ? ": results" : ": Tables III and IV") + "</h1>\n<p>";
  const bool armse = !(armse_table_markdown(r) + grid_best_markdown(r)).empty();
  s += summary_paragraph(r) +
       " Files: <a href=\"results.json\">results.json</a>, <a href=\"tables.md\">tables.md</a>, " +
       (armse ? "<a href=\"armse.md\">armse.md</a> (ARMSE against the trajectory truth), " : "") +
       "<a href=\"walks.csv\">walks.csv</a>.</p>\n";
  s += to_html(summary_table(r));
  if (!paper_columns(r).empty()) s += to_html(main_table(r, Metric::kEP)) + to_html(main_table(r, Metric::kAbsED));
  for (const auto& d : report_datasets(r))
    for (const auto& t : catalog_tables(r, d)) s += to_html(t);
  if (!figures.empty()) {
    s += "<h2>Figures</h2>\n";
    for (const auto& f : figures)
      s += "<figure><img src=\"figures/" + f.file + "\" alt=\"" + f.file + "\"><figcaption>" + f.caption +
           "</figcaption></figure>\n";
  }
  s += "<h2>Per-cell statistics and comparisons</h2>\n";
  for (Metric m : kMetrics) s += to_html(cell_statistics_table(r, m));
  if (welch_tables_shown(r))
    for (Metric m : kMetrics) s += to_html(comparisons_table(r, m));
  if (const auto note = welch_tables_note(r); !note.empty()) s += "<p class=\"note\">" + note + "</p>\n";
  return s + "</body></html>\n";
}

void write_outputs(const std::string& dir, const SweepResults& r, const OutputOptions& o) {
  const fs::path d(dir);
  std::vector<Figure> figures;
  if (o.figures) {
    figures = make_figures(r);
    std::error_code ec;
    fs::create_directories(d / "figures", ec);
    if (ec || !fs::is_directory(d / "figures"))
      throw std::runtime_error("cannot write " + (d / "figures").string() + ": not a folder and cannot be made one" +
                               (ec ? ": " + ec.message() : ""));
  }
  FileSet files;  // every output or none
  files.add((d / "results.json").string(), results_to_json(r));
  files.add((d / "tables.md").string(), tables_markdown(r));
  files.add((d / "walks.csv").string(), walks_csv(r));
  if (const auto armse = armse_table_markdown(r) + grid_best_markdown(r); !armse.empty())
    files.add((d / "armse.md").string(), armse);  // trajectory-truth sweeps (PyShoe's VICON trials)
  for (const auto& f : figures) files.add((d / "figures" / f.file).string(), f.svg);
  files.add((d / "index.html").string(), index_html(r, figures));
  files.commit();
}

void write_shard_outputs(const std::string& dir, const SweepResults& r) {
  if (r.provenance.shard.empty()) throw std::logic_error("write_shard_outputs: the results are not a shard's");
  const fs::path d(dir);
  write_file_atomic((d / "walks.csv").string(), walks_csv(r));
  if (r.figures) write_file_atomic((d / "trajectories.json").string(), trajectories_to_json(r));
  write_file_atomic((d / "results.json").string(), results_to_json(r));
}

}  // namespace pdr::reports
