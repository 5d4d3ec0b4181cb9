#include "experiments/runner.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <set>
#include <stdexcept>

#include "datasets/input_error.hpp"
#include "datasets/formats/loader.hpp"
#include "datasets/formats/plausibility.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "experiments/dataset_sources.hpp"
#include "experiments/progress.hpp"
#include "experiments/score.hpp"
#include "experiments/truth_report.hpp"
#include "experiments/pyshoe_truth.hpp"
#include "reports/build_info.hpp"
#include "reports/tables.hpp"

#ifndef PDR_VERSION
#define PDR_VERSION "unknown"
#endif

namespace pdr::experiments {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

std::vector<RecordingRef> list_recordings(const SweepConfig& c) {
  std::vector<RecordingRef> refs;
  for (std::size_t d = 0; d < c.datasets.size(); ++d) dataset_source(c.datasets[d].kind).list(c, d, refs);
  if (refs.empty()) throw std::invalid_argument(c.path + ": no recordings match the configurations of this sweep");
  return refs;
}

Materialized materialize(const SweepConfig& c, const RecordingRef& ref) {
  return dataset_source(ref.kind).load(c, ref);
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
  for (const auto& d : c.datasets) dataset_source(d.kind).describe(d, r);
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
    if (dataset_source(ref.kind).described()) {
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
      for (const auto& warning : plausible.warnings)
        std::cerr << "pdrbench: warning: " + ref.path + ": " + warning + "\n";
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
      w.dataset = dataset_source(ref.kind).name(ds);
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
        if (plausible.error.empty())
          run = algorithm.run(datasets::run_input(rec));
        else
          run.diag.failure = plausible.error;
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
        if (dataset_source(ref.kind).described() || (!std::holds_alternative<datasets::LengthTruth>(rec.truth) &&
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
  for (const auto& note : reports::grouped_setting_notes(p.settings_not_applied))
    std::cerr << "pdrbench: warning: " << note << "\n";
  p.command_line = o.command_line;
  p.threads = static_cast<std::size_t>(arena.max_concurrency());
  p.shard = o.shard.active() ? o.shard.text() : "";
  p.total_jobs = total;
  p.seconds_load = std::chrono::duration<double>(t1 - t0).count();
  p.seconds_run = std::chrono::duration<double>(t2 - t1).count();
  return results;
}

}  // namespace pdr::experiments
