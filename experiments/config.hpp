#pragma once
// The sweep configuration (YAML, field units written beside each value, unknown keys are errors
// naming file:line). Example and every key: configs/paper.yaml. Converted once, here: algorithm
// parameters go through set_field_parameter (field units -> SI); lengths are metres.
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/formats/csv_format.hpp"
#include "engine/algorithm.hpp"
#include "experiments/algorithm_config.hpp"
#include "engine/ins/mpu6050.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "reports/sweep.hpp"

namespace pdr::experiments {

enum class DatasetKind { kSimulated, kReal, kEmulated, kFiles, kCatalog };
const char* dataset_kind_name(DatasetKind k);

struct DatasetSpec {
  DatasetKind kind = DatasetKind::kSimulated;
  std::size_t line = 0;      ///< where it was declared (for messages)
  std::vector<int> imus{1};  ///< which IMU of each two-IMU walk
  // simulated
  std::size_t walks = 30;  ///< per configuration
  std::uint64_t seed = 1;
  std::string regime = "seed";  ///< "seed" (0.82-0.98 m/s) or "normal" (1.2-1.4 m/s)
  double length_m = 22.1;       ///< true circuit length D_T [m]
  // real and emulated: a folder of prototype files conf-<a1><g1><a2><g2>-*.csv
  std::string path;                     ///< resolved (absolute or relative to the working folder)
  std::optional<double> true_length_m;  ///< D_T; else the iez description's course
  bool strict_timestamps = false;       ///< time going back or jumping is an error (run --strict-time)
  // files: listed recordings in any --format layout (e.g. the x-io walks), in the column
  // `config`; catalog: a described dataset ({name: gdin}, {description: FILE}, or a `files`
  // dataset without config), its walks in a column of their own, named after it
  struct File {
    std::string path;     ///< resolved like `path`
    DeclaredTruth truth;  ///< what its description says of its truth (dataset_catalog.hpp)
  };
  std::vector<File> files;
  std::string format = "auto";                ///< iez, xio, si, auto or a resolved description file
  engine::RangeConfig config;                 ///< files: the configuration column these walks appear in
  std::string catalog;                        ///< catalog: the dataset's name (its column)
  std::shared_ptr<const DatasetEntry> entry;  ///< files and catalog: the description
  int align_stride = 3;                       ///< footstep truth: heading aligned on this stride
};

struct AlgorithmSpec {
  std::string label;                                            ///< unique; the table row
  std::string id;                                               ///< registered algorithm id
  std::vector<std::pair<std::string, std::string>> parameters;  ///< key, value in field units
  std::size_t line = 0;
  std::string grid_base;   ///< expanded from a `grid:`: the entry's own label
  std::string grid_value;  ///< and this run's grid value, as written
  std::string best_by;     ///< grid entries: the metric the best-value table minimises (reports/armse_tables.hpp)
};

struct OutputSpec {
  std::string dir;  ///< default output folder (relative to the working folder)
  bool figures = true;
  std::size_t trajectory_stride = 5;  ///< keep every n-th sample of each walk for the figures
};

struct SweepConfig {
  std::string path;  ///< the YAML file
  std::string text;  ///< its content (hashed into the provenance)
  std::string name;
  std::string description;
  std::vector<DatasetSpec> datasets;
  std::vector<AlgorithmSpec> algorithms;
  std::vector<engine::RangeConfig> configurations;
  reports::StatisticsOptions statistics;
  OutputSpec outputs;
};

/// Reads and validates a sweep configuration. Relative data paths resolve against the project
/// root (the nearest ancestor of the file holding .git, else the file's folder); `data_dir`
/// (--data) replaces the path of every real and emulated dataset; catalog datasets are looked
/// up below `data_root` (--data-root; resolve_data_root in dataset_catalog.hpp when absent).
/// `configurations` may be left out when every dataset is a catalog one. Throws
/// datasets::InputError (file, line, problem) for anything wrong.
SweepConfig load_sweep_config(const std::string& path, const std::optional<std::string>& data_dir = {},
                              const std::optional<std::string>& data_root = {});
SweepConfig parse_sweep_config(const std::string& text, const std::string& path,
                               const std::optional<std::string>& data_dir = {},
                               const std::optional<std::string>& data_root = {});

/// A configured instance of an algorithm entry (already validated by the loader), with a file
/// format's algorithm defaults applied first when given.
/// `recording`: the values a parameter may name (stance.threshold: G_shoe_opt); without, such
/// parameters stay at their defaults. `not_applied`, when given, receives the format's settings
/// the algorithm has no parameter for (apply_format_settings).
std::unique_ptr<engine::Algorithm> build_algorithm(const AlgorithmSpec& spec,
                                                   const datasets::CsvFormat* format = nullptr,
                                                   const std::map<std::string, double>* recording = nullptr,
                                                   SettingNotes* not_applied = nullptr);

/// FNV-1a 64-bit hash as 16 hex digits (config provenance).
std::string fnv1a_hex(std::string_view text);

}  // namespace pdr::experiments
