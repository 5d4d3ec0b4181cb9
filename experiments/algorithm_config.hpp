#pragma once
// Algorithm parameters from the outside world: "key=value" strings in the field units the
// registry documents, converted to SI here and only here.
#include <memory>
#include <string>
#include <string_view>

#include "datasets/csv_format.hpp"
#include "engine/algorithm.hpp"

namespace pdr::experiments {

/// Creates a registered algorithm; throws std::invalid_argument naming the known ids.
std::unique_ptr<engine::Algorithm> make_algorithm_or_throw(std::string_view id);

/// Sets `key` from a value in the parameter's field unit ("0.05", "true"); throws
/// std::invalid_argument with the list of keys when the key is unknown or the value bad.
void set_field_parameter(engine::Algorithm& a, std::string_view key, std::string_view value);

/// A file format's algorithm defaults (datasets::CsvFormat::algorithm_settings: the x-io
/// format's 400 Hz step, for one), applied before a user's own parameters; errors name the format.
/// A key the algorithm lacks but another registered algorithm has is skipped.
void apply_format_settings(engine::Algorithm& a, const datasets::CsvFormat& format);

/// "key=value" as given to --set.
void apply_assignment(engine::Algorithm& a, std::string_view assignment);

}  // namespace pdr::experiments
