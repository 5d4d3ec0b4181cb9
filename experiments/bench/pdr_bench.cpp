// Throughput of every stage of pdrbench (docs/results/speed.md), with Google Benchmark. Rates are per core
// (CPU time of the benchmark thread) except the whole sweep, which is wall time:
//   algorithm/real/<id>   samples/s on a real walk (IMU 1 of the C33 recording)
//   algorithm/sim/<id>    samples/s on a simulated walk (seed 1, walk 1, C33, IMU 1)
//   algorithm/xio/<id>    samples/s on x-io's long walk (28,132 samples, the format's settings):
//                         the RTS smoother's cost is the ratio of <id>+RTS to <id> (target <= 3)
//   loader                MB/s of the prototype CSV loader
//   simulator             simulated walks/s (both IMUs)
//   statistics/16_cells   statistics of the paper sweep (4 algorithms x 4 configurations x 30 walks)
//   paper_sweep/threads:N configs/paper.yaml end to end (simulation, runs, statistics, reports)
//   pyshoe/<what>         samples/s on PyShoe's VICON trial 2017-11-22-11-22-03 (6490 samples):
//                         PYSHOE with SHOE at the stored threshold, PYSHOE on the stored labels
//                         (the filter alone), and the MBGTD and SHOE statistics alone (W = 5)
// A benchmark whose input is missing reports an error naming the file and is skipped.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>
#include <string>

#include "datasets/formats/loader.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "engine/registry.hpp"
#include "experiments/algorithm_config.hpp"
#include "engine/stance/zv_detectors.hpp"
#include "experiments/config.hpp"
#include "experiments/heap.hpp"
#include "experiments/sweep_statistics.hpp"
#include "experiments/runner.hpp"
#include "reports/outputs.hpp"

namespace {

namespace fs = std::filesystem;
using namespace pdr;

const std::string kRealWalk = std::string(PDR_SHARED_DIR) + "/datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv";
const std::string kXioWalk = std::string(PDR_SHARED_DIR) + "/datasets/xio/long_walk.csv";
const std::string kPaperConfig = std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml";

// Loaded once; empty (with the reason in `error`) when the file is missing or bad.
struct Walks {
  engine::ImuSeries real, sim;
  std::string real_error;
  Walks() {
    try {
      if (!fs::exists(kRealWalk)) throw std::runtime_error("missing " + kRealWalk + " (set PDR_SHARED_DIR)");
      real = datasets::load_recording(kRealWalk).samples;
    } catch (const std::exception& e) {
      real_error = e.what();
    }
    const auto walk = datasets::sim::simulate_walk(datasets::sim::SimulationRequest{}, 1);
    sim = datasets::sim::to_recording(walk, 1, engine::RangeConfig{3, 3}).samples;
  }
};
const Walks& walks() {
  static const Walks w;
  return w;
}

void run_algorithm(benchmark::State& state, const std::string& id, bool real) {
  const auto& w = walks();
  if (real && w.real.empty()) {
    state.SkipWithError(("real walk not available: " + w.real_error).c_str());
    return;
  }
  const auto& imu = real ? w.real : w.sim;
  const auto algorithm = engine::make_algorithm(id);
  if (!algorithm->run(imu).ok()) {
    state.SkipWithError((id + " fails on this walk").c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->run(imu));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(imu.size()));
  state.counters["samples"] = static_cast<double>(imu.size());
}

// x-io's long walk with its format's algorithm defaults (400 Hz, timestamps), loaded once.
void run_on_xio(benchmark::State& state, const std::string& id) {
  static const auto loaded = []() -> std::optional<datasets::LoadedRecording> {
    if (!fs::exists(kXioWalk)) return std::nullopt;
    datasets::LoadOptions o;
    o.format = datasets::FileFormat::kXio;
    return datasets::load_with_format(kXioWalk, o);
  }();
  if (!loaded) {
    state.SkipWithError(("missing " + kXioWalk + " (set PDR_SHARED_DIR)").c_str());
    return;
  }
  const auto algorithm = engine::make_algorithm(id);
  experiments::apply_format_settings(*algorithm, loaded->format);
  const auto& imu = loaded->recording.samples;
  if (!algorithm->run(imu).ok()) {
    state.SkipWithError((id + " fails on this walk").c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->run(imu));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(imu.size()));
}

void BM_loader(benchmark::State& state) {
  if (!fs::exists(kRealWalk)) {
    state.SkipWithError(("missing " + kRealWalk).c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(datasets::load_recording(kRealWalk));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(fs::file_size(kRealWalk)));
}
BENCHMARK(BM_loader)->Name("loader")->Unit(benchmark::kMillisecond);

void BM_simulator(benchmark::State& state) {
  const datasets::sim::SimulationRequest request;
  int index = 1;
  for (auto _ : state) benchmark::DoNotOptimize(datasets::sim::simulate_walk(request, index++));
  state.SetItemsProcessed(state.iterations());  // walks/s
}
BENCHMARK(BM_simulator)->Name("simulator")->Unit(benchmark::kMillisecond);

// Walk records of the paper sweep, made once (the statistics benchmark times only the statistics).
const reports::SweepResults& paper_records() {
  static const reports::SweepResults r = [] {
    const auto config = experiments::load_sweep_config(kPaperConfig);
    return experiments::run_sweep(config, experiments::RunOptions{});
  }();
  return r;
}

void BM_statistics(benchmark::State& state) {
  if (!fs::exists(kPaperConfig)) {
    state.SkipWithError(("missing " + kPaperConfig).c_str());
    return;
  }
  const auto& records = paper_records();
  for (auto _ : state) {
    auto r = records;
    experiments::compute_statistics(r);
    benchmark::DoNotOptimize(r.cells.data());
  }
  state.counters["cells"] = static_cast<double>(records.algorithms.size() * records.configurations.size());
  state.counters["walks"] = static_cast<double>(records.walks.size());
}
BENCHMARK(BM_statistics)->Name("statistics/16_cells")->Unit(benchmark::kMillisecond);

void BM_paper_sweep(benchmark::State& state) {
  if (!fs::exists(kPaperConfig)) {
    state.SkipWithError(("missing " + kPaperConfig).c_str());
    return;
  }
  const auto out = fs::temp_directory_path() / "pdr_bench_paper";
  fs::create_directories(out);
  experiments::RunOptions o;
  o.threads = static_cast<std::size_t>(state.range(0));
  std::size_t runs = 0;
  for (auto _ : state) {
    const auto config = experiments::load_sweep_config(kPaperConfig);
    auto r = experiments::run_sweep(config, o);
    runs = r.walks.size();
    experiments::compute_statistics(r);
    reports::write_outputs(out.string(), r, {config.outputs.figures});
  }
  fs::remove_all(out);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(runs));  // walk runs/s
}
BENCHMARK(BM_paper_sweep)
    ->Name("paper_sweep")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

const std::string kPyshoeTrial = std::string(PDR_SHARED_DIR) + "/datasets/pyshoe-vicon/2017-11-22-11-22-03.mat";

const datasets::Recording* pyshoe_trial(benchmark::State& state) {
  static const std::optional<datasets::Recording> rec = []() -> std::optional<datasets::Recording> {
    try {
      return datasets::load_recording(kPyshoeTrial);
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }();
  if (!rec) state.SkipWithError(("missing or bad " + kPyshoeTrial).c_str());
  return rec ? &*rec : nullptr;
}

void BM_pyshoe(benchmark::State& state, bool stored_labels) {
  const auto* rec = pyshoe_trial(state);
  if (!rec) return;
  auto a = engine::make_algorithm("PYSHOE");
  if (stored_labels) {
    a->set_text_parameter("stance.detector", "labels");
    a->set_text_parameter("stance.labels", "zv_shoe_opt");
  } else {
    a->set_parameter("stance.threshold", rec->scalars.at("G_shoe_opt"));
  }
  const auto in = datasets::run_input(*rec);
  if (!a->run(in).ok()) {
    state.SkipWithError("PYSHOE fails on the trial");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(a->run(in));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rec->samples.size()));
}
BENCHMARK_CAPTURE(BM_pyshoe, shoe, false)->Name("pyshoe/PYSHOE_shoe")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_pyshoe, labels, true)->Name("pyshoe/PYSHOE_stored_labels")->Unit(benchmark::kMillisecond);

void BM_pyshoe_statistic(benchmark::State& state, bool mbgtd) {
  const auto* rec = pyshoe_trial(state);
  if (!rec) return;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        mbgtd ? engine::mbgtd_statistic(rec->samples, 5)
              : engine::shoe_statistic(rec->samples, 5, 0.00098 * 0.00098, 8.7266463e-5 * 8.7266463e-5, 9.8029));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rec->samples.size()));
}
BENCHMARK_CAPTURE(BM_pyshoe_statistic, mbgtd, true)->Name("pyshoe/mbgtd_W5")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_pyshoe_statistic, shoe, false)->Name("pyshoe/shoe_W5")->Unit(benchmark::kMicrosecond);

// One benchmark per registered algorithm and walk kind.
const bool registered = [] {
  for (auto make : engine::algorithm_factories()) {
    const std::string id = make()->id();
    benchmark::RegisterBenchmark(("algorithm/real/" + id).c_str(), run_algorithm, id, true)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("algorithm/sim/" + id).c_str(), run_algorithm, id, false)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("algorithm/xio/" + id).c_str(), run_on_xio, id)->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace

// BENCHMARK_MAIN with the executables' heap setting (experiments/heap.hpp), so repeated runs
// measure the algorithm, not the VM's page faults.
int main(int argc, char** argv) {
  pdr::experiments::keep_freed_heap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
