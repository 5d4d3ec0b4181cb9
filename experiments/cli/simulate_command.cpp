#include <filesystem>
#include <iostream>

#include "datasets/formats/iez_csv.hpp"
#include "datasets/sim/sim_writer.hpp"
#include "reports/atomic_file.hpp"
#include "experiments/cli/commands.hpp"

namespace pdr::cli {

namespace {
struct SimulateOptions {
  std::string config = "C33";
  int walks = 30;
  std::uint64_t seed = 1;
  int first = 1;
  std::string out;
  std::string regime = "seed";
  double length = 22.1;
  int dlpf = 0;
};

int run_simulate(const SimulateOptions& o) {
  datasets::sim::SimulationRequest r;
  const auto config = engine::parse_config_code(o.config);
  if (!config) throw std::invalid_argument("unknown configuration '" + o.config + "' (C00 .. C33)");
  r.config = *config;
  r.seed = o.seed;
  r.walks = o.walks;
  r.first_index = o.first;
  r.regime = datasets::sim::parse_regime(o.regime);
  r.length_m = o.length;
  r.settings.sensor.dlpf_cfg = o.dlpf;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw std::runtime_error("cannot create output directory " + o.out + ": " + ec.message());
  for (int i = r.first_index; i < r.first_index + r.walks; ++i) {
    const auto walk = datasets::sim::simulate_walk(r, i);
    const std::string base = (std::filesystem::path(o.out) / walk.name).string();
    reports::FileSet files;  // the walk and its truth together
    files.add(base, datasets::format_iez_csv(walk.rows));
    files.add(base + ".truth.json", datasets::sim::format_truth_json(walk, r, i));
    files.commit();
    std::cout << (std::filesystem::path(o.out) / walk.name).string() << '\n';
  }
  if (r.regime == datasets::sim::Regime::kNormal)
    std::cerr << "pdrbench: note: the normal-speed regime (1.2-1.4 m/s) is an extrapolation beyond the real walks\n";
  return 0;
}
}  // namespace

void add_simulate_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Write simulated walks (prototype CSV + truth JSON) of one configuration");
  sub->add_option("--config,-c", o->config, "Range configuration C<a><g> of both IMUs")->required();
  sub->add_option("--walks,-n", o->walks, "Number of walks")->check(CLI::Range(1, 99));
  sub->add_option("--seed", o->seed, "Seed: walk i of seed s is always the same walk");
  sub->add_option("--first", o->first, "Index of the first walk")->check(CLI::Range(1, 99));
  sub->add_option("--out,-o", o->out, "Output directory")->required();
  sub->add_option("--regime", o->regime,
                  "seed (0.82-0.98 m/s, like the real walks) or normal (1.2-1.4 m/s, extrapolated)");
  sub->add_option("--length", o->length, "Perimeter of the rectangular course, the walks' true length [m]")
      ->check(CLI::Range(10.0, 1000.0));
  sub->add_option("--dlpf", o->dlpf, "MPU-6050 DLPF_CFG 0..6")->check(CLI::Range(0, 6));
  sub->callback([o, &exit_code] { exit_code = run_simulate(*o); });
}

}  // namespace pdr::cli
