// pdrbench run CONFIG: the sweep of a YAML config, its outputs, Tables III and IV on stdout.
#include <unistd.h>

#include <chrono>
#include <iostream>

#include "experiments/cli/commands.hpp"
#include "experiments/config.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "experiments/runner.hpp"
#include "experiments/sweep_run.hpp"
#include "experiments/shipped_configs.hpp"
#include "reports/atomic_file.hpp"
#include "reports/outputs.hpp"
#include "reports/tables.hpp"

namespace pdr::cli {

namespace {
struct RunCli {
  std::string config;
  std::string out;
  std::size_t threads = 0;
  std::string data;
  std::string data_root;
  std::string shard;
  std::vector<std::string> catalogs;
  bool strict_time = false;
};

int run(const RunCli& o) {
  const auto t0 = std::chrono::steady_clock::now();
  experiments::set_catalog_dirs(o.catalogs);
  auto config = experiments::load_sweep_config(experiments::resolve_config(o.config),
                                               o.data.empty() ? std::nullopt : std::optional(o.data),
                                               o.data_root.empty() ? std::nullopt : std::optional(o.data_root));
  for (auto& d : config.datasets) d.strict_timestamps = o.strict_time;
  experiments::RunOptions ro;
  ro.threads = o.threads;
  if (!o.shard.empty()) ro.shard = experiments::parse_shard(o.shard);
  const std::string out = o.out.empty() ? config.outputs.dir : o.out;
  reports::ensure_writable_dir(out);  // before any work
  ro.progress = ::isatty(STDERR_FILENO) != 0;
  ro.command_line =
      "pdrbench run " + o.config + (o.out.empty() ? "" : " --out " + o.out) +
      (o.threads ? " --threads " + std::to_string(o.threads) : "") + (o.data.empty() ? "" : " --data " + o.data) +
      (o.data_root.empty() ? "" : " --data-root " + o.data_root) + (o.shard.empty() ? "" : " --shard " + o.shard) +
      [&] {
        std::string c;
        for (const auto& d : o.catalogs) c += " --catalog " + d;
        return c;
      }() +
      (o.strict_time ? " --strict-time" : "");
  const auto results = experiments::run_and_write(config, ro, {out, true});
  if (!ro.shard.active())
    std::cout << reports::main_tables_markdown(results) << reports::catalog_tables_markdown(results);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cerr << "pdrbench: " << results.walks.size() << " walk runs"
            << (ro.shard.active()
                    ? " (shard " + ro.shard.text() + " of " + std::to_string(results.provenance.total_jobs) + " jobs)"
                    : "")
            << ", " << results.failed()
            << (ro.shard.active() ? " failed; wrote the shard's walks (no statistics) to "
                                  : " failed (excluded from statistics); wrote ")
            << out << " in " << reports::fixed(s, 2) << " s\n";
  return 0;
}
}  // namespace

void add_run_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RunCli>();
  auto* sub = app.add_subcommand(
      "run", "Run the sweep of a YAML config; write results.json, tables.md, walks.csv, figures, index.html");
  sub->add_option("CONFIG", o->config,
                  "Sweep config (YAML), e.g. configs/paper.yaml; a bare name such as paper.yaml not in the working "
                  "folder is taken from the shipped configs")
      ->required();
  sub->add_option("--out,-o", o->out, "Output folder (default: outputs.dir of the config)");
  sub->add_option("--threads,-j", o->threads, "Worker threads (default: all cores)");
  sub->add_option("--data", o->data, "Folder of real walks, replacing the path of every real and emulated dataset");
  sub->add_option("--data-root", o->data_root,
                  "Folder of the catalog datasets (default $PDR_DATA_ROOT, else ../shared/datasets)");
  sub->add_option("--catalog", o->catalogs,
                  "Also read the dataset descriptions (*.yaml) of this folder, before the shipped ones (repeatable; "
                  "also PDR_CATALOG)");
  sub->add_option("--shard", o->shard,
                  "Run only slice K of N of the job list (K/N, 1-based): writes its walks, no statistics; combine all "
                  "N with `pdrbench merge`");
  sub->add_flag("--strict-time", o->strict_time,
                "Timestamps going back or jumping in a real walk are an error, not a warning");
  sub->callback([o, &exit_code] { exit_code = run(*o); });
}

}  // namespace pdr::cli
