// pdrbench bench: throughput of one algorithm on the user's own recording, so
// algorithms can be compared on one's data in one line. One thread; the file is loaded once.
#include <chrono>
#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>

#include "datasets/formats/loader.hpp"
#include "datasets/formats/plausibility.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/cli/commands.hpp"
#include "datasets/catalog/format_file.hpp"

namespace pdr::cli {

namespace {
struct BenchOptions {
  std::string file;
  int imu = 1;
  std::string algorithm = "9IEZ";
  std::string format = "auto";
  std::vector<std::string> settings;
  double seconds = 2.0;
};

// CPU time of this thread [s]: on a shared machine it measures the algorithm, not the queue
// for the core (the wall-clock rate is reported beside it).
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int run_bench(const BenchOptions& o) {
  auto algorithm = experiments::make_algorithm_or_throw(o.algorithm);
  datasets::LoadOptions load;
  load.imu = o.imu;
  experiments::select_format(o.format, load);
  const auto loaded = datasets::load_with_format(o.file, load);
  const auto& rec = loaded.recording;
  for (const auto& note : experiments::apply_format_settings(*algorithm, loaded.format))  // as walk: the format's first
    std::cerr << "pdrbench: warning: " << note << "\n";
  for (const auto& s : o.settings) experiments::apply_assignment(*algorithm, s, &rec.scalars);
  const auto input = datasets::run_input(rec);
  // The same plausibility check as walk and the sweep (datasets/formats/plausibility.hpp): the cause
  // (no gravity, a unit mix-up) rather than the filter's symptom.
  const auto plausible = datasets::assess_plausibility(rec.samples);
  for (const auto& w : plausible.warnings) std::cerr << "pdrbench: warning: " << o.file << ": " << w << "\n";
  if (!plausible.error.empty()) {
    std::cerr << "pdrbench: " << o.file << ": " << algorithm->id() << " failed: " << plausible.error << "\n";
    return 2;
  }
  // A failing run would time the early exit, not the algorithm: refuse it.
  const auto first = algorithm->run(input);
  if (!first.ok()) {
    std::cerr << "pdrbench: " << o.file << ": " << algorithm->id() << " failed: " << first.diag.failure << "\n";
    return 2;
  }
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const double cpu_start = thread_cpu_s();
  const auto budget = std::chrono::duration<double>(o.seconds);
  std::size_t runs = 0;
  std::size_t checksum = 0;  // keeps the optimiser from dropping the runs
  do {
    checksum += algorithm->run(input).diag.updates;
    ++runs;
  } while (Clock::now() - start < budget);
  const double cpu = thread_cpu_s() - cpu_start;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  if (checksum != runs * first.diag.updates)
    throw std::runtime_error("bench: runs disagree (non-deterministic algorithm?)");
  const double total = static_cast<double>(rec.samples.size()) * static_cast<double>(runs);
  nlohmann::json j;
  j["algorithm"] = algorithm->id();
  j["samples"] = rec.samples.size();
  j["runs"] = runs;
  j["samples_per_s"] = total / cpu;  // per core: samples over this thread's CPU time
  j["wall_samples_per_s"] = total / elapsed;
  std::cout << j.dump() << "\n";
  return 0;
}
}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<BenchOptions>();
  auto* sub =
      app.add_subcommand("bench", "Time one algorithm on one recording (one thread) and print samples/s as JSON");
  sub->add_option("FILE", o->file, "Recording (prototype CSV or SI CSV with a header)")->required();
  sub->add_option("--algorithm,-a", o->algorithm, "Registered algorithm id (see `pdrbench algorithms`)");
  sub->add_option("--imu", o->imu, "IMU of a prototype file (1 or 2); gaitmap: 1 left, 2 right foot")
      ->check(CLI::Range(1, 2));
  sub->add_option("--seconds", o->seconds, "How long to keep running the algorithm [s]")
      ->check(CLI::Range(0.01, 3600.0));
  sub->add_option("--format", o->format,
                  "File format as for walk: auto, iez, xio, si, a catalog dataset (gdin, gaitmap, fgo, pyshoe-vicon), "
                  "or a format description (YAML) file");
  sub->add_option("--set", o->settings, "Algorithm parameter key=value in its field unit (repeatable)");
  sub->callback([o, &exit_code] { exit_code = run_bench(*o); });
}

}  // namespace pdr::cli
