// pdrbench merge DIR... --out DIR: shards of one sweep -> the outputs of the unsharded run.
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "datasets/formats/csv_text.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/sweep_statistics.hpp"
#include "reports/atomic_file.hpp"
#include "reports/outputs.hpp"
#include "reports/results_json.hpp"
#include "reports/tables.hpp"

namespace pdr::cli {

namespace {
struct MergeCli {
  std::vector<std::string> dirs;
  std::string out;
};

int merge(const MergeCli& o) {
  namespace fs = std::filesystem;
  // Everything is read and checked before the output folder exists: a failed merge leaves none.
  std::vector<reports::SweepResults> parts;
  std::vector<std::string> names, without;
  for (const auto& d : o.dirs) {
    const auto path = (fs::path(d) / "results.json").string();
    if (!fs::is_regular_file(path)) {  // a shard that failed or never ran; named below by its number
      without.push_back(d);
      continue;
    }
    auto part = reports::results_from_json(datasets::read_text_file(path), path);
    const auto tpath = (fs::path(d) / "trajectories.json").string();
    if (part.provenance.shard.empty())
      throw std::invalid_argument(d +
                                  ": not a shard's results (merge combines the outputs of `pdrbench run --shard K/N`)");
    if (part.figures) {
      if (!fs::is_regular_file(tpath))
        throw std::invalid_argument(d + ": no trajectories.json, which the figures (outputs.figures) are drawn from");
      reports::trajectories_from_json(datasets::read_text_file(tpath), tpath, part);
    }
    parts.push_back(std::move(part));
    names.push_back(d);
  }
  std::string empty_dirs;
  for (const auto& d : without) empty_dirs += (empty_dirs.empty() ? "" : ", ") + d;
  const std::string no_results =
      without.empty() ? "" : " (no results.json in " + empty_dirs + ": rerun the missing shards, then merge)";
  if (parts.empty()) throw std::invalid_argument("no shard results to merge" + no_results);
  reports::SweepResults merged;
  try {
    merged = experiments::merge_results(std::move(parts), names);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(e.what() + no_results);
  }
  if (!without.empty())  // every shard is there, yet a folder given holds nothing: said, not skipped
    throw std::invalid_argument("every shard is present, but " + empty_dirs + " holds no results.json");
  merged.provenance.command_line = "pdrbench merge";
  for (const auto& d : o.dirs) merged.provenance.command_line += " " + d;
  merged.provenance.command_line += " --out " + o.out;
  experiments::compute_statistics(merged);
  const bool existed = fs::exists(o.out);
  reports::ensure_writable_dir(o.out);
  try {
    reports::write_outputs(o.out, merged, {merged.figures});
  } catch (...) {
    std::error_code ec;
    if (!existed) fs::remove_all(o.out, ec);  // no half-written result
    throw;
  }
  std::cout << reports::main_tables_markdown(merged) << reports::catalog_tables_markdown(merged);
  std::cerr << "pdrbench: merged " << o.dirs.size() << " shards, " << merged.walks.size() << " walk runs, "
            << merged.failed() << " failed (excluded from statistics)"
            << (merged.figures ? "" : "; no figures (outputs.figures: false)") << "; wrote " << o.out << "\n";
  return 0;
}
}  // namespace

void add_merge_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MergeCli>();
  auto* sub = app.add_subcommand("merge", "Combine the output folders of `pdrbench run --shard K/N` into one result");
  sub->add_option("DIRS", o->dirs, "Output folders of the shards")->required();
  sub->add_option("--out,-o", o->out, "Output folder of the merged result")->required();
  sub->callback([o, &exit_code] { exit_code = merge(*o); });
}

}  // namespace pdr::cli
