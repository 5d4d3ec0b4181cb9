#include "experiments/dataset_sources.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "datasets/formats/iez_csv.hpp"
#include "datasets/input_error.hpp"
#include "datasets/formats/loader.hpp"
#include "datasets/sim/range_emulation.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "datasets/catalog/format_file.hpp"

namespace pdr::experiments {

namespace fs = std::filesystem;

datasets::Recording emulate_narrower(const std::string& path, int imu, engine::RangeConfig source,
                                     engine::RangeConfig target) {
  // The one range emulation (datasets/sim/range_emulation.hpp) on the prototype's counts.
  const auto rows = datasets::sim::emulate_ranges(datasets::read_iez_csv(path), source, target);
  auto rec = datasets::to_recording(rows, imu, target, path);
  // Appended piece by piece: GCC 12's -Wrestrict misfires on a concatenation with a temporary here.
  rec.id += '@';
  rec.id += engine::config_code(target);
  rec.source = path + " (" + engine::config_code(source) + " emulated as " + engine::config_code(target) + ")";
  return rec;
}

namespace {

RecordingRef ref_of(std::size_t d, const DatasetSpec& ds, engine::RangeConfig config) {
  RecordingRef ref;
  ref.dataset = d;
  ref.kind = ds.kind;
  ref.config = config;
  ref.column = engine::config_code(config);
  return ref;
}

/// The embedded simulator's walks, generated inside their jobs (docs/methods/simulator.md).
class SimulatedSource final : public DatasetSource {
 public:
  void list(const SweepConfig& c, std::size_t d, std::vector<RecordingRef>& out) const override {
    const auto& ds = c.datasets[d];
    for (const auto target : c.configurations) {
      auto ref = ref_of(d, ds, target);
      for (std::size_t w = 0; w < ds.walks; ++w)
        for (int imu : ds.imus) {
          ref.walk_index = w;
          ref.imu = imu;
          ref.id = datasets::recording_id(datasets::sim::walk_file_name(target, ds.seed, static_cast<int>(w) + 1), imu,
                                          datasets::SensorNaming::kImuNumber);
          out.push_back(ref);
        }
    }
  }
  Materialized load(const SweepConfig& c, const RecordingRef& ref) const override {
    const auto& ds = c.datasets[ref.dataset];
    datasets::sim::SimulationRequest req;
    req.config = ref.config;
    req.seed = ds.seed;
    req.walks = 1;
    req.regime = datasets::sim::parse_regime(ds.regime);
    req.length_m = ds.length_m;
    // Walk k of a seed is generated alone, in whatever job and thread needs it.
    const auto walk = datasets::sim::simulate_walk(req, static_cast<int>(ref.walk_index) + 1);
    return {datasets::sim::to_recording(walk, ref.imu, ref.config), std::nullopt};
  }
  void describe(const DatasetSpec& d, reports::SweepResults& r) const override {
    char buf[160];
    std::snprintf(buf, sizeof buf, "simulated: %zu walks per configuration, seed %llu, regime %s, length %g m", d.walks,
                  static_cast<unsigned long long>(d.seed), d.regime.c_str(), d.length_m);
    r.provenance.datasets.push_back(buf);
    r.provenance.seeds.push_back(d.seed);
  }
  std::string name(const DatasetSpec&) const override { return "simulated"; }
};

/// Prototype files of a folder, sorted by name, with their IMUs' configurations.
std::vector<std::string> prototype_files(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("conf-", 0) == 0 && e.path().extension() == ".csv")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw datasets::InputError(dir, 0, "no prototype files conf-<a1><g1><a2><g2>-*.csv in this folder");
  return files;
}

/// The prototype's real walks, each in the column of its own configuration (real), or
/// re-quantised to every configuration of the sweep from the files wide enough (emulated).
class PrototypeSource final : public DatasetSource {
 public:
  explicit PrototypeSource(bool emulated) : emulated_(emulated) {}
  void list(const SweepConfig& c, std::size_t d, std::vector<RecordingRef>& out) const override {
    const auto& ds = c.datasets[d];
    const auto files = prototype_files(ds.path);
    for (const auto target : c.configurations) {
      auto ref = ref_of(d, ds, target);
      for (const auto& f : files)
        for (int imu : ds.imus) {
          const auto own = datasets::config_from_filename(f, imu);
          if (!own) continue;
          const auto name = datasets::recording_id(f, imu, datasets::SensorNaming::kImuNumber);
          if (!emulated_) {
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
          out.push_back(ref);
        }
    }
  }
  Materialized load(const SweepConfig& c, const RecordingRef& ref) const override {
    const auto& ds = c.datasets[ref.dataset];
    Materialized m;
    if (emulated_) {
      m.recording = emulate_narrower(ref.path, ref.imu, ref.source_config, ref.config);
    } else {
      datasets::LoadOptions o;
      o.format = datasets::FileFormat::kIez;
      o.imu = ref.imu;
      o.config = ref.config;
      o.true_length_m = ds.true_length_m;
      o.strict_timestamps = ds.strict_timestamps;
      m.recording = datasets::load_recording(ref.path, o);
    }
    if (ds.true_length_m) m.recording.true_length_m = *ds.true_length_m;
    return m;
  }
  void describe(const DatasetSpec& d, reports::SweepResults& r) const override {
    r.provenance.datasets.push_back(name(d) + ": " + d.path);
  }
  std::string name(const DatasetSpec&) const override { return emulated_ ? "emulated" : "real"; }

 private:
  bool emulated_;
};

/// A dataset description's files (a catalog entry, a user's description, a sweep's inline files
/// dataset), read in its format with the truth it declares. With a configuration (`config`) its
/// walks appear in that column of the paper's tables; without, in a column of their own.
class DescribedSource final : public DatasetSource {
 public:
  explicit DescribedSource(bool own_column) : own_column_(own_column) {}
  void list(const SweepConfig& c, std::size_t d, std::vector<RecordingRef>& out) const override {
    const auto& ds = c.datasets[d];
    if (!own_column_ &&
        std::find(c.configurations.begin(), c.configurations.end(), ds.config) == c.configurations.end())
      return;  // listed walks appear in their own configuration column only
    auto ref = ref_of(d, ds, ds.config);
    if (own_column_) {
      ref.config = {};
      ref.column = ds.catalog;
    }
    for (std::size_t i = 0; i < ds.files.size(); ++i)
      for (int imu : ds.imus) {
        ref.walk_index = i;
        ref.imu = imu;
        ref.path = ds.files[i].path;
        ref.id = datasets::recording_id(ref.path, imu, datasets::sensor_naming(ds.format, ds.imus.size()));
        out.push_back(ref);
      }
  }
  Materialized load(const SweepConfig& c, const RecordingRef& ref) const override {
    const auto& ds = c.datasets[ref.dataset];
    datasets::LoadOptions o;
    select_format(ds.format, o);
    o.imu = ref.imu;
    const auto& truth = ds.files[ref.walk_index].truth;
    o.true_length_m = truth.length_m;
    o.strict_timestamps = ds.strict_timestamps;
    auto loaded = datasets::load_with_format(ref.path, o);
    Materialized m{std::move(loaded.recording), std::move(loaded.format)};
    apply_declared_truth(m.recording, truth);
    if (ds.true_length_m) m.recording.true_length_m = *ds.true_length_m;
    return m;
  }
  void describe(const DatasetSpec& d, reports::SweepResults& r) const override {
    if (!own_column_) {
      std::string s = "files (" + d.format + ", as " + engine::config_code(d.config) + "):";
      for (const auto& f : d.files) s += " " + f.path;
      r.provenance.datasets.push_back(s);
      return;
    }
    const auto& e = d.entry;
    r.provenance.datasets.push_back("catalog " + d.catalog + ": " + std::to_string(d.files.size()) + " files (" +
                                    (e->origin.empty() ? "described in " + e->file : e->origin) + ")");
    if (std::find(r.configurations.begin(), r.configurations.end(), d.catalog) == r.configurations.end())
      r.configurations.push_back(d.catalog);
    reports::CatalogDataset fd{
        e->name, e->title, e->citation, e->origin, e->truth.kind.empty() ? "none" : e->truth.kind, {}};
    for (const auto& f : e->published) {
      reports::PublishedFigure pf{f.metric, f.value, {}, f.method, f.source};
      for (const auto& [file, v] : f.per_file) pf.per_file.emplace_back(file, v);
      fd.published.push_back(std::move(pf));
    }
    r.catalog_datasets.push_back(std::move(fd));
  }
  std::string name(const DatasetSpec& d) const override { return own_column_ ? d.catalog : "files"; }
  bool described() const override { return own_column_; }

 private:
  bool own_column_;
};

}  // namespace

const DatasetSource& dataset_source(DatasetKind k) {
  static const SimulatedSource simulated;
  static const PrototypeSource real(false), emulated(true);
  static const DescribedSource files(false), catalog(true);
  switch (k) {
    case DatasetKind::kSimulated:
      return simulated;
    case DatasetKind::kReal:
      return real;
    case DatasetKind::kEmulated:
      return emulated;
    case DatasetKind::kFiles:
      return files;
    case DatasetKind::kCatalog:
      break;
  }
  return catalog;
}

}  // namespace pdr::experiments
