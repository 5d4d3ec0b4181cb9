#pragma once
// Algorithm parameters from the outside world: "key=value" strings in the field units the
// registry documents, converted to SI here and only here.
#include <map>
#include <stdexcept>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/formats/csv_format.hpp"
#include "engine/algorithm.hpp"

namespace pdr::experiments {

/// Creates a registered algorithm; throws std::invalid_argument naming the known ids.
std::unique_ptr<engine::Algorithm> make_algorithm_or_throw(std::string_view id);

/// Named numbers of one recording (datasets::Recording::scalars, e.g. PyShoe's G_shoe_opt).
using RecordingValues = std::map<std::string, double>;

/// A parameter names a recording value (stance.threshold=G_shoe_opt) the recording lacks: the
/// recording's problem, which a caller may report against its file.
struct MissingRecordingValue : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Sets `key` from a value in the parameter's field unit ("0.05", "true"), one of a choice
/// parameter's names (stance.detector=shoe) or a text (stance.labels=zv_vicon_opt); throws
/// std::invalid_argument with the list of keys when the key is unknown or the value bad. A
/// number that may come from the recording (ParameterInfo::from_recording) may instead name a
/// recording value: with `recording` it is looked up (missing: MissingRecordingValue), without
/// (a config checked before any recording is read) it is accepted as a name and left unset.
void set_field_parameter(engine::Algorithm& a, std::string_view key, std::string_view value,
                         const RecordingValues* recording = nullptr);

/// Whether `value` is written as a name (letter or _ first), not a number.
bool names_a_value(std::string_view value);

/// Settings that reached no parameter of an algorithm, each said in words with its source, key
/// and value ("format xio: alignment.seconds = 2 not applied: XIO has no such parameter"). The
/// harness prints them as warnings and stores them with the results: nothing is dropped in
/// silence.
using SettingNotes = std::vector<std::string>;

/// Whether `key` is one of the recording facts every algorithm receives in RunInput::facts
/// (dt, time.use_timestamps, alignment.seconds).
bool is_recording_fact(std::string_view key);

/// A file format's algorithm defaults (datasets::CsvFormat::algorithm_settings: the x-io
/// format's 400 Hz step, for one), applied before a user's own parameters. A key the algorithm
/// does not declare is not applied and comes back as a note, unless it is a recording fact and
/// the algorithm reads those from RunInput::facts; a key no registered algorithm declares is a
/// typo (std::invalid_argument naming the format).
SettingNotes apply_format_settings(engine::Algorithm& a, const datasets::CsvFormat& format);

/// "key=value" as given to --set.
void apply_assignment(engine::Algorithm& a, std::string_view assignment, const RecordingValues* recording = nullptr);

}  // namespace pdr::experiments
