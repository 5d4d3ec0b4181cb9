#pragma once
// One walk as `pdrbench walk` does it: the recording loaded from its options, the algorithm
// configured in the walk's order, the run, and the JSON record walk prints. The command line and
// the Python module (experiments/python) both call these, so both give the same numbers.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "datasets/formats/loader.hpp"
#include "engine/algorithm.hpp"
#include "experiments/algorithm_config.hpp"

namespace pdr::experiments {

struct WalkInput {
  std::string file;
  int imu = 1;
  std::string format = "auto";          ///< auto, iez, xio, si or a format description (YAML) file
  std::string config;                   ///< C<a><g> overriding the file name; empty = from the file
  std::optional<double> true_length_m;  ///< D_T; 22.1 m otherwise
  bool strict_time = false;
  std::string foot;  ///< "left" / "right" instead of imu where the format knows its feet (datasets::LoadOptions)
  /// A dataset description file or a catalog name: its format, and the truth of the file of it
  /// whose pattern FILE's name matches (dataset_catalog.hpp). Empty: none.
  std::string dataset;
};

/// Reads the recording; throws datasets::InputError / std::invalid_argument on bad input.
/// `truth_from`, when given, receives where the recording's truth was taken from, in words.
datasets::LoadedRecording load_walk(const WalkInput& in, std::string* truth_from = nullptr);

/// Sets `a` (from make_algorithm_or_throw) in walk's order: the parameter file's values
/// (configs/algorithms.yaml layout; empty = none), then the format's settings (when `format` is
/// given), then the "key=value" assignments in field units as --set takes them. The format comes
/// after the file because what it sets is a fact of its recordings (their step, their timestamps,
/// durations in seconds), while a parameter file's dt is the paper's 100 Hz (or PyShoe's 200 Hz):
/// `--params configs/algorithms.yaml` on an x-io walk must not integrate 400 Hz data at 10 ms.
/// Only --set, which names this walk, overrides the format. An assignment may name a value of
/// `rec` (stance.threshold=G_shoe_opt); one it lacks is an InputError naming the recording. Throws
/// std::invalid_argument or datasets::InputError naming the key, value or file:line.
/// Returns the settings of the parameter file and the format the algorithm has no parameter for
/// (SettingNotes), for the output.
SettingNotes configure_walk_algorithm(engine::Algorithm& a, const datasets::CsvFormat* format,
                                      const std::string& params_file, const std::vector<std::string>& assignments,
                                      const datasets::Recording* rec = nullptr);

struct WalkOutcome {
  engine::RunResult result;
  nlohmann::json record;              ///< what walk prints; null when the run failed
  std::vector<std::string> warnings;  ///< time-step warnings, without the "pdrbench: warning: " prefix
  std::string failure;                ///< "<file>: <id> failed: <why>"; empty when the run succeeded
};

/// Runs `a` on `rec`. `file` names the recording in the record and the messages; `format_name`
/// is the format it was read in (null in the record when empty, e.g. a Python user's arrays).
/// `truth_from` (load_walk's) goes into the record's ground_truth object as "from";
/// `not_applied` (configure_walk_algorithm's notes) into its "settings_not_applied" and warnings.
WalkOutcome run_walk(const engine::Algorithm& a, const datasets::Recording& rec, const std::string& file,
                     const std::string& format_name, const std::string& truth_from = {},
                     const SettingNotes& not_applied = {});

}  // namespace pdr::experiments
