#pragma once
// The dataset catalog (configs/datasets/*.yaml, compiled into the binary): one entry per public
// dataset with ground truth. Every key of an entry:
//
//   name: gdin                      # also the --format name of its files
//   title: ...                      # one line
//   origin: "GitHub repository owner/name, folder ..."   # where a user gets it (public)
//   licence: MIT
//   citation: ...
//   folder: gdin                    # below the data root
//   files: ["SensorConnectData_*.csv"]          # globs (* ? [..]) or {path, true_length}
//   format: gdin                    # iez, xio, gdin, gaitmap, fgo, pyshoe-vicon
//   imus: [1]                       # which IMU (gaitmap: 1 left, 2 right foot)
//   rate: 200 # Hz
//   ground_truth: {kind: footsteps, source: ..., align_stride: 3}  # trajectory | footsteps | closed_loop | length
//   true_length: 22.1 # m         # optional; else from the ground truth
//   closed_loop: false
//   flat_floor: true                # the floor is level (for a level-floor constraint)
//   published:                      # the owners' figures, each with where it comes from
//     - {metric: footstep_error_mean_m, value: 0.31 | per_file: {FILE: value}, method: ..., source: ...}
//
// Unknown keys are errors naming file:line. The data root is --data-root, else $PDR_DATA_ROOT,
// else ../shared/datasets relative to the working folder.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pdr::experiments {

struct PublishedFigure {
  std::string metric;  ///< a key of walk's ground_truth object (e.g. ate_2d_m) or EP / abs_ED
  std::optional<double> value;            ///< one figure for the dataset
  std::map<std::string, double> per_file;  ///< or one per file name
  std::string method;
  std::string source;
};

struct CatalogFile {
  std::string pattern;                  ///< glob relative to the dataset folder
  std::optional<double> true_length_m;  ///< D_T of the files it matches [m]
};

struct DatasetEntry {
  std::string file;  ///< the catalog file it came from (messages)
  std::string name, title, origin, licence, citation, folder, format;
  std::vector<CatalogFile> files;
  std::vector<int> imus{1};
  double rate_hz = 0.0;
  std::string truth_kind;   ///< trajectory, footsteps, closed_loop, length
  std::string truth_source;
  int align_stride = 3;     ///< footsteps: heading aligned on stride 0 -> this stride
  std::optional<double> true_length_m;
  bool closed_loop = false;
  bool flat_floor = false;
  std::vector<PublishedFigure> published;
};

/// Parses one catalog file; throws datasets::InputError naming file:line.
DatasetEntry parse_catalog_entry(const std::string& text, const std::string& file);
/// The compiled-in catalog, in name order.
const std::vector<DatasetEntry>& dataset_catalog();
/// The entry of that name, or nullptr.
const DatasetEntry* find_dataset(const std::string& name);

/// --data-root, else $PDR_DATA_ROOT, else ../shared/datasets (relative to the working folder).
/// A root given (option or variable) that does not exist or is not a folder: std::invalid_argument.
std::string resolve_data_root(const std::optional<std::string>& cli);

/// The files of `e` below `root`, sorted, with the true length that applies to each.
struct FoundFile {
  std::string path;
  std::optional<double> true_length_m;
};
std::vector<FoundFile> find_dataset_files(const DatasetEntry& e, const std::string& root);

}  // namespace pdr::experiments
