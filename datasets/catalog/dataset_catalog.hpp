#pragma once
// Dataset descriptions (YAML, read at run time): the six shipped ones in configs/datasets/ and a
// user's anywhere. Every key (docs/usage/datasets.md):
//
//   name: gdin                      # the dataset's column in the tables
//   title: ...                      # one line
//   origin: "GitHub repository owner/name, folder ..."   # where a user gets it (public), in words
//   url: https://github.com/owner/name/tree/COMMIT/folder  # the same, as an address to fetch
//   licence: MIT
//   citation: ...
//   folder: gdin                    # files below the data root; without it, beside the description
//   files: ["SensorConnectData_*.csv"]   # one glob or a list: globs (* ? [..]), paths, or
//                                        # {path: ..., truth: {length_m: 25}} with a truth of its own
//   format: gdin                    # a built-in name, or a format file relative to the description
//   imus: [1]                       # which IMU of a file holding several (gaitmap: 1 left, 2 right foot)
//   rate: 200 # Hz                  # optional
//   floor: flat                     # flat | uneven: the floor is level (for a level-floor constraint)
//   truth:                          # what is known of the true motion; none: no truth figure
//     kind: footsteps               # trajectory | footsteps (loaded by the format), closed_loop, length;
//                                   # optional: closed_loop and length_m imply it
//     closed_loop: true             # the walker ends where the walk started
//     length_m: 22.1 # m            # the walk's length (EP and ED, paper eqs. 30-31)
//     source: ...                   # where the truth comes from, in words
//     align_stride: 3               # footsteps: heading aligned on stride 0 -> this stride
//     file:                         # trajectory | footsteps: a truth file beside each recording
//       path: "{name}_gt.csv"       #   {name}: the recording's file name without extension; {imu}
//       columns: {t: time, x: X, y: Y, z: Z}  # names or 1-based numbers; footsteps {stride, x, y[, z]};
//                                   #   a trajectory without t has one row per IMU sample
//       time_unit: s                #   s | ms | us
//       time_offset: 0 # s          #   added to the truth's times to put them on the IMU's clock
//       position_unit: m            #   m | cm | mm
//       delimiter: ","              #   also skip_lines, header (true)
//       frame: "room, z up"         #   in words; left_handed: true for a mirrored frame
//   published:                      # the owners' figures, each with where it comes from
//     - {metric: footstep_error_mean_m, value: 0.31 | per_file: {FILE: value}, method: ..., source: ...}
//   checksums:                      # the files as published: `pdrbench datasets --verify` checks a copy
//     - {file: SensorConnectData_31.csv, bytes: 1366144, sha256: 64 hex digits}   # relative to the folder
//
// Unknown keys are errors naming file:line. The data root is --data-root, else $PDR_DATA_ROOT,
// else ../shared/datasets relative to the working folder. The catalog is every description
// found in the catalog folders (catalog_dirs), the first of a name winning.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "datasets/recording.hpp"
#include "datasets/formats/truth_file.hpp"

namespace pdr::experiments {

class YamlReader;

struct PublishedFigure {
  std::string metric;                      ///< a key of walk's ground_truth object (e.g. ate_2d_m) or EP / abs_ED
  std::optional<double> value;             ///< one figure for the dataset
  std::map<std::string, double> per_file;  ///< or one per file name
  std::string method;
  std::string source;
};

/// What a description says of the true motion (`truth:`), for the dataset or one file.
struct DeclaredTruth {
  std::string kind;      ///< trajectory, footsteps, closed_loop, length; empty: none
  std::string source;    ///< in words
  int align_stride = 3;  ///< footsteps: heading aligned on stride 0 -> this stride
  std::optional<double> length_m;
  bool closed_loop = false;
  std::string from;  ///< "FILE:LINE" of the description key that said it (walk's output)
  /// A trajectory or footsteps read from a file beside each recording (`truth.file`); none: the
  /// format loads such truth itself, or there is none.
  std::optional<datasets::TruthFileSpec> file;
};

struct CatalogFile {
  std::string pattern;                 ///< glob or path relative to the dataset's folder
  std::size_t line = 0;                ///< in the description (messages)
  std::optional<DeclaredTruth> truth;  ///< this file's own truth, over the dataset's
};

/// One file of `checksums:`, as its publisher's copy is: size and SHA-256.
struct FileChecksum {
  std::string file;  ///< relative to the dataset's folder, no ".." and no glob
  std::uintmax_t bytes = 0;
  std::string sha256;    ///< 64 lower-case hex digits
  std::size_t line = 0;  ///< in the description (messages)
};

struct DatasetEntry {
  std::string file;  ///< the description it came from (messages)
  std::string name, title, origin, licence, citation;
  std::string url;       ///< the public origin as an http(s) address; empty: not given
  std::string folder;    ///< below the data root; empty: `base_dir`
  std::string base_dir;  ///< where files without `folder` are found (the description's folder)
  std::string format;    ///< a built-in name or the resolved path of a format file
  std::vector<CatalogFile> files;
  std::vector<int> imus{1};
  std::optional<double> rate_hz;
  DeclaredTruth truth;
  bool flat_floor = false;
  std::vector<PublishedFigure> published;
  std::vector<FileChecksum> checksums;  ///< empty: none given (verify says so)
};

/// Parses one description; relative paths (format file, files) resolve against `base_dir`
/// (default: the folder of `file`). Throws datasets::InputError naming file:line.
DatasetEntry parse_catalog_entry(const std::string& text, const std::string& file, const std::string& base_dir = {});
/// Reads and parses a description file.
DatasetEntry read_dataset_description(const std::string& path);
/// The keys of a description, read from a YAML map (a sweep's inline `files` dataset takes
/// them too, plus the `extra` keys its reader handles itself).
DatasetEntry read_description_node(const YamlReader& r, const YAML::Node& n, const std::string& base_dir,
                                   std::initializer_list<const char*> extra = {});

/// Folders searched for descriptions, in order: those set with set_catalog_dirs (--catalog),
/// $PDR_CATALOG (':'-separated), the installed share/pdrbench/configs/datasets beside the
/// executable's bin/, then the source tree's configs/datasets. The first two must exist.
std::vector<std::string> catalog_dirs();
/// The --catalog folders (replacing any set before).
void set_catalog_dirs(const std::vector<std::string>& dirs);
/// Every description of the catalog folders, in name order (first of a name wins). Throws
/// datasets::InputError for a bad description or a missing --catalog / PDR_CATALOG folder.
const std::vector<DatasetEntry>& dataset_catalog();
/// The entry of that name, or nullptr.
const DatasetEntry* find_dataset(const std::string& name);

/// --data-root, else $PDR_DATA_ROOT, else ../shared/datasets (relative to the working folder).
/// A root given (option or variable) that does not exist or is not a folder: std::invalid_argument.
std::string resolve_data_root(const std::optional<std::string>& cli);

/// One file of a dataset, with the truth that applies to it (its own, else the dataset's).
struct FoundFile {
  std::string path;
  DeclaredTruth truth;
};
struct FileProblem {
  std::size_t line = 0;  ///< of the pattern in the description
  std::string text;      ///< "glob '*.txt' matches no file in DIR", "DIR/x.csv is a folder, not a file", ...
};
struct FoundFiles {
  std::vector<FoundFile> files;       ///< in the order of the patterns, a glob's in name order
  std::string dir;                    ///< the folder searched
  std::vector<FileProblem> problems;  ///< a pattern that found nothing, a folder, a missing file
};
/// The folder of `e`'s files: `root`/folder, or its base_dir without a folder.
std::string dataset_dir(const DatasetEntry& e, const std::string& root);
/// The files of `e`: below dataset_dir(e, root).
FoundFiles find_dataset_files(const DatasetEntry& e, const std::string& root);

/// What `--verify` found for one file.
enum class FileState {
  ok,          ///< size and SHA-256 as listed
  missing,     ///< listed, not there
  truncated,   ///< listed, smaller than listed
  changed,     ///< listed, same size and another SHA-256, or larger
  unreadable,  ///< listed, cannot be read (permission, I/O error)
  not_a_file,  ///< listed, a folder (or other non-file) is there
  not_listed,  ///< found by `files:` but not in `checksums:` (not checked)
};
const char* to_string(FileState s);

struct FileCheck {
  std::string file;  ///< relative to the dataset's folder
  FileState state = FileState::ok;
  std::string detail;    ///< sizes, hashes or the system's reason
  std::size_t line = 0;  ///< of the checksum entry, or of the `files:` pattern (not listed)
};
struct DatasetCheck {
  std::string dir;               ///< the folder checked
  bool has_checksums = false;    ///< false: nothing could be verified
  std::vector<FileCheck> files;  ///< the listed ones in listed order, then the not listed
  std::uintmax_t bytes_hashed = 0;
  /// Every listed file ok (and some listed); files not listed do not make it fail.
  bool ok() const;
};
/// Checks the files of `e` below `root` against its `checksums:`. Never throws for a file's
/// problem: each is a state.
DatasetCheck verify_dataset_files(const DatasetEntry& e, const std::string& root);

/// Size and SHA-256 of the files `e`'s patterns find, of those `extra` patterns (globs relative to
/// the dataset's folder, e.g. truth files the format reads beside them) find, and of the files
/// its `checksums:` already lists, in file-name order. A pattern that finds nothing or a listed
/// file that cannot be read: InputError naming it.
std::vector<FileChecksum> compute_checksums(const DatasetEntry& e, const std::string& root,
                                            const std::vector<std::string>& extra = {});
/// The `checksums:` block of a description for `sums` (what `datasets --checksums` prints), with
/// `comment` on its first line.
std::string checksums_yaml(const std::vector<FileChecksum>& sums, const std::string& comment = {});

/// The truth of the file of `e` whose pattern matches `path`'s file name (its own, else the
/// dataset's); nullopt when no pattern matches.
std::optional<DeclaredTruth> truth_for_file(const DatasetEntry& e, const std::string& path);

/// The catalog dataset read in format `format_name` with a file pattern matching `path`'s name
/// (a prototype file conf-*.csv: iez, the paper's course), or nullptr.
const DatasetEntry* catalog_entry_for(const std::string& path, const std::string& format_name);

/// Gives `rec` the declared truth: a truth file's trajectory or footsteps (found beside the
/// recording's file, rec.source; datasets::InputError naming the truth file:line when it is bad),
/// else when its format loaded none a length or a closed loop; also sets its walk length from
/// `truth.length_m`.
void apply_declared_truth(datasets::Recording& rec, const DeclaredTruth& truth);

}  // namespace pdr::experiments
