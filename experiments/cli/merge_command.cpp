// pdrbench merge DIR... --out DIR: shards of one sweep -> the outputs of the unsharded run.
#include <filesystem>
#include <iostream>

#include "datasets/csv_text.hpp"
#include "experiments/cli/commands.hpp"
#include "experiments/results.hpp"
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
  reports::ensure_writable_dir(o.out);
  std::vector<reports::SweepResults> parts;
  bool trajectories = true;
  for (const auto& d : o.dirs) {
    const auto path = (fs::path(d) / "results.json").string();
    std::string text;
    try {
      text = datasets::read_text_file(path);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(std::string(e.what()) + " (each argument of merge is the --out folder of a shard)");
    }
    auto part = reports::results_from_json(text, path);
    const auto tpath = (fs::path(d) / "trajectories.json").string();
    if (fs::exists(tpath)) reports::trajectories_from_json(datasets::read_text_file(tpath), tpath, part);
    else trajectories = false;
    parts.push_back(std::move(part));
  }
  auto merged = experiments::merge_results(std::move(parts));
  merged.provenance.command_line = "pdrbench merge";
  for (const auto& d : o.dirs) merged.provenance.command_line += " " + d;
  merged.provenance.command_line += " --out " + o.out;
  experiments::compute_statistics(merged);
  reports::write_outputs(o.out, merged, {trajectories, false});
  std::cout << reports::main_tables_markdown(merged);
  std::cerr << "pdrbench: merged " << o.dirs.size() << " shards, " << merged.walks.size() << " walk runs, "
            << merged.failed() << " failed (excluded from statistics)"
            << (trajectories ? "" : "; no figures (a shard lacks trajectories.json)") << "; wrote " << o.out << "\n";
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
