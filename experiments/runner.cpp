#include "experiments/runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "datasets/iez_csv.hpp"
#include "experiments/format_file.hpp"
#include "datasets/input_error.hpp"
#include "datasets/loader.hpp"
#include "datasets/plausibility.hpp"
#include "datasets/sim/range_emulation.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "engine/metrics.hpp"
#include "experiments/dataset_catalog.hpp"
#include "experiments/score.hpp"
#include "experiments/truth_report.hpp"
#include "experiments/truth_metrics.hpp"
#include "reports/build_info.hpp"

#ifndef PDR_VERSION
#define PDR_VERSION "unknown"
#endif

namespace pdr::experiments {

namespace fs = std::filesystem;

namespace {

/// Prototype files of a folder, sorted by name, with their IMUs' configurations.
std::vector<std::string> prototype_files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("conf-", 0) == 0 && e.path().extension() == ".csv")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw datasets::InputError(dir, 0, "no prototype files conf-<a1><g1><a2><g2>-*.csv in this folder");
  return files;
}

datasets::Recording materialize_simulated(const SweepConfig& c, const RecordingRef& ref) {
  const auto& ds = c.datasets[ref.dataset];
  datasets::sim::SimulationRequest req;
  req.config = ref.config;
  req.seed = ds.seed;
  req.walks = 1;
  req.regime = datasets::sim::parse_regime(ds.regime);
  req.length_m = ds.length_m;
  // Walk k of a seed is generated alone, in whatever job and thread needs it.
  const auto walk = datasets::sim::simulate_walk(req, static_cast<int>(ref.walk_index) + 1);
  return datasets::sim::to_recording(walk, ref.imu, ref.config);
}

std::vector<reports::Point2> downsample(const std::vector<engine::Vec3>& n_pos, std::size_t stride) {
  std::vector<reports::Point2> out;
  if (n_pos.empty()) return out;
  out.reserve(n_pos.size() / stride + 2);
  for (std::size_t k = 0; k < n_pos.size(); k += stride)
    out.push_back({static_cast<float>(n_pos[k].x()), static_cast<float>(n_pos[k].y())});
  if ((n_pos.size() - 1) % stride != 0)
    out.push_back({static_cast<float>(n_pos.back().x()), static_cast<float>(n_pos.back().y())});
  return out;
}

/// Live progress on stderr: done/total, rate, ETA; only when asked (stderr is a terminal).
class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on), total_(total), start_(clock::now()) {
    if (on_) thread_ = std::thread([this] { loop(); });
  }
  ~Progress() {
    if (!on_) return;
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    print();
    std::fputc('\n', stderr);
  }
  void add(std::size_t n) { done_.fetch_add(n, std::memory_order_relaxed); }

 private:
  using clock = std::chrono::steady_clock;
  void loop() {
    std::unique_lock lock(m_);
    while (!cv_.wait_for(lock, std::chrono::milliseconds(200), [this] { return stop_; })) print();
  }
  void print() const {
    const auto done = done_.load(std::memory_order_relaxed);
    const double s = std::chrono::duration<double>(clock::now() - start_).count();
    const double rate = s > 0.0 ? static_cast<double>(done) / s : 0.0;
    const double eta = rate > 0.0 ? static_cast<double>(total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r%zu/%zu walk runs, %.0f/s, ETA %.1f s   ", done, total_, rate, eta);
    std::fflush(stderr);
  }
  bool on_;
  std::size_t total_;
  clock::time_point start_;
  std::atomic<std::size_t> done_{0};
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace

datasets::Recording emulate_narrower(const std::string& path, int imu, engine::RangeConfig source,
                                     engine::RangeConfig target) {
  // The one range emulation (datasets/sim/range_emulation.hpp) on the prototype's counts.
  const auto rows = datasets::sim::emulate_ranges(datasets::read_iez_csv(path), source, target);
  auto rec = datasets::to_recording(rows, imu, target, path);
  rec.id += "@" + engine::config_code(target);
  rec.source = path + " (" + engine::config_code(source) + " emulated as " + engine::config_code(target) + ")";
  return rec;
}

std::vector<RecordingRef> list_recordings(const SweepConfig& c) {
  std::vector<RecordingRef> refs;
  for (std::size_t d = 0; d < c.datasets.size(); ++d) {
    const auto& ds = c.datasets[d];
    if (ds.kind == DatasetKind::kCatalog) {  // its own column, whatever the configurations
      RecordingRef ref;
      ref.dataset = d;
      ref.kind = ds.kind;
      ref.column = ds.catalog;
      for (std::size_t i = 0; i < ds.files.size(); ++i)
        for (int imu : ds.imus) {
          ref.walk_index = i;
          ref.imu = imu;
          ref.path = ds.files[i].path;
          const auto name = fs::path(ref.path).filename().string();
          // The loader's recording ids (iez "#imuN", gaitmap "#left"/"#right"), known before loading.
          ref.id = ds.format == "iez"       ? name + "#imu" + std::to_string(imu)
                   : ds.format == "gaitmap" ? name + (imu == 2 ? "#right" : "#left")
                   : ds.imus.size() > 1     ? name + "#imu" + std::to_string(imu)
                                            : name;
          refs.push_back(ref);
        }
      continue;
    }
    std::vector<std::string> files;
    if (ds.kind == DatasetKind::kReal || ds.kind == DatasetKind::kEmulated) files = prototype_files(ds.path);
    for (const auto target : c.configurations) {
      RecordingRef ref;
      ref.dataset = d;
      ref.kind = ds.kind;
      ref.config = target;
      ref.column = engine::config_code(target);
      if (ds.kind == DatasetKind::kFiles) {  // listed walks, in their own configuration column only
        if (!(ds.config == target)) continue;
        for (std::size_t i = 0; i < ds.files.size(); ++i)
          for (int imu : ds.imus) {
            ref.walk_index = i;
            ref.imu = imu;
            ref.path = ds.files[i].path;
            ref.id = fs::path(ref.path).filename().string() + (ds.imus.size() > 1 ? "#imu" + std::to_string(imu) : "");
            refs.push_back(ref);
          }
        continue;
      }
      if (ds.kind == DatasetKind::kSimulated) {
        for (std::size_t w = 0; w < ds.walks; ++w)
          for (int imu : ds.imus) {
            ref.walk_index = w;
            ref.imu = imu;
            ref.id = datasets::sim::walk_file_name(target, ds.seed, static_cast<int>(w) + 1) + "#imu" +
                     std::to_string(imu);
            refs.push_back(ref);
          }
        continue;
      }
      for (const auto& f : files)
        for (int imu : ds.imus) {
          const auto own = datasets::config_from_filename(f, imu);
          if (!own) continue;
          const auto name = fs::path(f).filename().string() + "#imu" + std::to_string(imu);
          if (ds.kind == DatasetKind::kReal) {
            if (!(*own == target)) continue;
            ref.id = name;
          } else {
            // Only sources wide enough for every configuration of the sweep, so each
            // configuration is compared on the same physical walks.
            if (!std::all_of(c.configurations.begin(), c.configurations.end(),
                             [&](auto t) { return datasets::sim::can_emulate(*own, t); }))
              continue;
            ref.source_config = *own;
            ref.id = name + "@" + engine::config_code(target);
          }
          ref.path = f;
          ref.imu = imu;
          refs.push_back(ref);
        }
    }
  }
  if (refs.empty())
    throw std::invalid_argument(c.path + ": no recordings match the configurations of this sweep");
  return refs;
}

Materialized materialize(const SweepConfig& c, const RecordingRef& ref) {
  const auto& ds = c.datasets[ref.dataset];
  Materialized m;
  auto& rec = m.recording;
  switch (ref.kind) {
    case DatasetKind::kSimulated: m.recording = materialize_simulated(c, ref); return m;
    case DatasetKind::kReal: {
      datasets::LoadOptions o;
      o.format = datasets::FileFormat::kIez;
      o.imu = ref.imu;
      o.config = ref.config;
      o.true_length_m = ds.true_length_m;
      o.strict_timestamps = ds.strict_timestamps;
      rec = datasets::load_recording(ref.path, o);
      break;
    }
    case DatasetKind::kEmulated: rec = emulate_narrower(ref.path, ref.imu, ref.source_config, ref.config); break;
    case DatasetKind::kCatalog:
    case DatasetKind::kFiles: {
      datasets::LoadOptions o;
      select_format(ds.format, o);
      o.imu = ref.imu;
      const auto& truth = ds.files[ref.walk_index].truth;
      o.true_length_m = truth.length_m;
      o.strict_timestamps = ds.strict_timestamps;
      auto loaded = datasets::load_with_format(ref.path, o);
      rec = std::move(loaded.recording);
      apply_declared_truth(rec, truth);
      m.format = std::move(loaded.format);
      break;
    }
  }
  if (ds.true_length_m) rec.true_length_m = *ds.true_length_m;
  return m;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto bad = [&] { return std::invalid_argument("--shard takes K/N with 1 <= K <= N, got '" + text + "'"); };
  if (slash == std::string::npos) throw bad();
  std::size_t k = 0, n = 0;
  try {
    std::size_t used = 0;
    k = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw bad();
    n = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  if (k < 1 || k > n) throw bad();
  return {k - 1, n};
}

std::pair<std::size_t, std::size_t> shard_range(std::size_t total, const Shard& s) {
  return {total * s.index / s.count, total * (s.index + 1) / s.count};
}

reports::SweepResults results_skeleton(const SweepConfig& c) {
  reports::SweepResults r;
  for (const auto& a : c.algorithms) {
    r.algorithms.push_back({a.label, a.id, a.parameters});
    if (!a.grid_base.empty()) r.grid_best_by[a.grid_base] = a.best_by;
  }
  for (const auto rc : c.configurations) r.configurations.push_back(engine::config_code(rc));
  r.statistics = c.statistics;
  r.figures = c.outputs.figures;
  auto& p = r.provenance;
  p.version = PDR_VERSION;
  p.git_revision = reports::build_git_revision();
  p.config_path = c.path;
  p.config_name = c.name;
  p.config_hash = fnv1a_hex(c.text);
  for (const auto& d : c.datasets) {
    if (d.kind == DatasetKind::kSimulated) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "simulated: %zu walks per configuration, seed %llu, regime %s, length %g m",
                    d.walks, static_cast<unsigned long long>(d.seed), d.regime.c_str(), d.length_m);
      p.datasets.push_back(buf);
      p.seeds.push_back(d.seed);
    } else if (d.kind == DatasetKind::kFiles) {
      std::string s = "files (" + d.format + ", as " + engine::config_code(d.config) + "):";
      for (const auto& f : d.files) s += " " + f.path;
      p.datasets.push_back(s);
    } else if (d.kind == DatasetKind::kCatalog) {
      const auto& e = d.entry;
      p.datasets.push_back("catalog " + d.catalog + ": " + std::to_string(d.files.size()) + " files (" +
                           (e->origin.empty() ? "described in " + e->file : e->origin) + ")");
      if (std::find(r.configurations.begin(), r.configurations.end(), d.catalog) == r.configurations.end())
        r.configurations.push_back(d.catalog);
      reports::FieldDataset fd{e->name, e->title, e->citation, e->origin, e->truth.kind.empty() ? "none" : e->truth.kind, {}};
      for (const auto& f : e->published) {
        reports::PublishedFigure pf{f.metric, f.value, {}, f.method, f.source};
        for (const auto& [file, v] : f.per_file) pf.per_file.emplace_back(file, v);
        fd.published.push_back(std::move(pf));
      }
      r.field_datasets.push_back(std::move(fd));
    } else {
      p.datasets.push_back(std::string(dataset_kind_name(d.kind)) + ": " + d.path);
    }
  }
  return r;
}

reports::SweepResults run_sweep(const SweepConfig& c, const RunOptions& o) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto results = results_skeleton(c);
  const auto refs = list_recordings(c);
  std::vector<std::unique_ptr<engine::Algorithm>> algorithms;
  for (const auto& a : c.algorithms) algorithms.push_back(build_algorithm(a));
  const std::size_t n_alg = algorithms.size();
  const std::size_t total = refs.size() * n_alg;
  const auto range = shard_range(total, o.shard);  // no structured binding: clang 14 cannot capture one
  const std::size_t begin = range.first, end = range.second;
  auto& walks = results.walks;
  walks.resize(end - begin);
  const std::size_t first_rec = begin / n_alg, last_rec = end == begin ? first_rec : (end - 1) / n_alg + 1;
  const auto t1 = clock::now();

  Progress progress(o.progress, end - begin);
  std::mutex notes_mutex;  // the settings an algorithm had no parameter for, each said once
  std::set<std::string> not_applied;
  const auto run_recording = [&](std::size_t r) {
    const auto& ref = refs[r];
    // Materialised inside the job: only a few recordings are alive at once.
    const auto& ds = c.datasets[ref.dataset];
    Materialized mat;
    std::string load_failure;
    if (ref.kind == DatasetKind::kCatalog) {
      // A bad file of a catalog dataset fails its walks with the reason; the sweep goes on.
      try {
        mat = materialize(c, ref);
      } catch (const datasets::InputError& e) {
        load_failure = std::string("cannot load: ") + e.what();
      } catch (const std::invalid_argument& e) {
        load_failure = std::string("cannot load: ") + e.what();
      }
    } else {
      mat = materialize(c, ref);
    }
    const auto& rec = mat.recording;
    const auto& format = mat.format;
    // Once per recording, as `walk` does (experiments/walk.cpp): warnings with their figure, and
    // a recording nothing can run on fails its walks with the cause.
    datasets::Plausibility plausible;
    if (load_failure.empty()) {
      plausible = datasets::assess_plausibility(rec.samples);
      for (const auto& warning : plausible.warnings) std::cerr << "pdrbench: warning: " + ref.path + ": " + warning + "\n";
    }
    engine::FootstepSettings footsteps = engine::kDefaultFootstep;
    footsteps.align_stride = ds.align_stride;
    const std::size_t a0 = std::max(begin, r * n_alg) - r * n_alg;
    const std::size_t a1 = std::min(end, (r + 1) * n_alg) - r * n_alg;
    for (std::size_t a = a0; a < a1; ++a) {
      const std::size_t job = r * n_alg + a;
      auto& w = walks[job - begin];
      w.job = job;
      w.algorithm = c.algorithms[a].label;
      w.algorithm_id = c.algorithms[a].id;
      w.config = ref.column;
      w.walk = load_failure.empty() ? rec.id : ref.id;
      w.dataset = ref.kind == DatasetKind::kCatalog ? ds.catalog : dataset_kind_name(ref.kind);
      w.walk_id = w.dataset + "/" + w.walk;
      w.imu = load_failure.empty() ? rec.imu : ref.imu;
      if (!load_failure.empty()) {
        w.failure = load_failure;
        progress.add(1);
        continue;
      }
      w.samples = rec.samples.size();
      w.true_length_m = rec.true_length_m;
      w.clipped_accel = rec.clipped.accel_samples;
      w.clipped_gyro = rec.clipped.gyro_samples;
      w.truth_kind = datasets::truth_kind(rec.truth);
      // A format's defaults come first, the sweep's parameters over them (a fresh algorithm per job).
      // Per recording too when the recording holds values a parameter may name (G_shoe_opt).
      const bool own = (format && !format->algorithm_settings.empty()) || !rec.scalars.empty();
      engine::RunResult run;
      w.grid_base = c.algorithms[a].grid_base;
      w.grid_value = c.algorithms[a].grid_value;
      try {
        std::unique_ptr<engine::Algorithm> mine;
        if (own) {
          SettingNotes notes;
          mine = build_algorithm(c.algorithms[a], format ? &*format : nullptr, &rec.scalars, &notes);
          if (!notes.empty()) {
            const std::lock_guard lock(notes_mutex);
            not_applied.insert(notes.begin(), notes.end());
          }
        }
        const auto& algorithm = own ? *mine : *algorithms[a];
        w.detector = detector_of(algorithm);
        w.stored_armse_2d_m = stored_figure(rec, w.detector);
        if (plausible.error.empty()) run = algorithm.run(datasets::run_input(rec));
        else run.diag.failure = plausible.error;
      } catch (const std::invalid_argument& e) {  // a recording value the config names is missing
        run.diag.failure = e.what();
      }
      if (!run.ok()) {
        w.failure = run.diag.failure;
      } else {
        TruthPaths paths;
        const auto scored = score(rec, run, footsteps, c.outputs.figures ? &paths : nullptr);
        const auto& m = scored.walk;
        w.EP = m.EP;  // none without a walk length (walks.csv leaves them empty)
        w.ED = m.ED;
        w.distance_m = m.D_E;
        w.displacement_m = m.D_if;
        w.stationary_fraction = scored.stance_fraction;
        // Every walk with a truth beyond its length keeps its truth figures (the reports show each
        // such dataset); EP and ED above already cover a length.
        if (ref.kind == DatasetKind::kCatalog || (!std::holds_alternative<datasets::LengthTruth>(rec.truth) &&
                                                  !std::holds_alternative<std::monostate>(rec.truth)))
          w.truth = scored.truth;
        if (c.outputs.figures) {
          w.trajectory = downsample(run.n_pos, c.outputs.trajectory_stride);
          w.aligned_path = downsample(paths.estimate, c.outputs.trajectory_stride);
          w.truth_path = std::holds_alternative<datasets::FootstepTruth>(rec.truth)
                             ? downsample(paths.truth, 1)
                             : downsample(paths.truth, c.outputs.trajectory_stride);
        }
        // PyShoe's alignment is undefined (0/0) when the estimate is still at its start at the
        // fallback index (ZVR on the crawling trial 2018-02-09-11-16-53): no figure, not NaN.
        if (scored.pyshoe && std::isfinite(scored.pyshoe->armse_2d_m)) {
          w.armse_2d_m = scored.pyshoe->armse_2d_m;
          w.armse_3d_m = scored.pyshoe->armse_3d_m;
        }
      }
      progress.add(1);
    }
  };
  const int threads = o.threads > 0 ? static_cast<int>(o.threads) : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(first_rec, last_rec, 1), [&](const auto& block) {
      for (std::size_t r = block.begin(); r != block.end(); ++r) run_recording(r);
    });
  });
  const auto t2 = clock::now();
  auto& p = results.provenance;
  p.settings_not_applied.assign(not_applied.begin(), not_applied.end());
  for (const auto& note : not_applied) std::cerr << "pdrbench: warning: " << note << "\n";
  p.command_line = o.command_line;
  p.threads = static_cast<std::size_t>(arena.max_concurrency());
  p.shard = o.shard.active() ? o.shard.text() : "";
  p.total_jobs = total;
  p.seconds_load = std::chrono::duration<double>(t1 - t0).count();
  p.seconds_run = std::chrono::duration<double>(t2 - t1).count();
  return results;
}

}  // namespace pdr::experiments
