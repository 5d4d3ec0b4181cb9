#include "experiments/algorithm_config.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include "engine/registry.hpp"

namespace pdr::experiments {

std::unique_ptr<engine::Algorithm> make_algorithm_or_throw(std::string_view id) {
  if (auto a = engine::make_algorithm(id)) return a;
  std::string known;
  for (auto make : engine::algorithm_factories()) known += (known.empty() ? "" : ", ") + make()->id();
  throw std::invalid_argument("unknown algorithm '" + std::string(id) + "' (registered: " + known + ")");
}

bool names_a_value(std::string_view value) {
  if (value.empty() || !(std::isalpha(static_cast<unsigned char>(value[0])) || value[0] == '_')) return false;
  return std::all_of(value.begin(), value.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

void set_field_parameter(engine::Algorithm& a, std::string_view key, std::string_view value,
                         const RecordingValues* recording) {
  for (const auto& p : a.parameters()) {
    if (p.key != key) continue;
    if (p.type == engine::ParameterType::kChoice) {
      std::string names;
      for (const auto& c : p.choices) names += (names.empty() ? "" : ", ") + c;
      if (std::find(p.choices.begin(), p.choices.end(), value) == p.choices.end() ||
          !a.set_text_parameter(p.key, value))
        throw std::invalid_argument("parameter " + p.key + " is one of " + names + ", got '" + std::string(value) +
                                    "'");
      return;
    }
    if (p.type == engine::ParameterType::kName) {
      if (!names_a_value(value) || !a.set_text_parameter(p.key, value))
        throw std::invalid_argument("parameter " + p.key +
                                    " needs a variable name (letters, digits, _; at most 63), got '" +
                                    std::string(value) + "'");
      return;
    }
    double v = 0.0;
    if (p.from_recording && names_a_value(value)) {
      if (!recording) return;  // checked per recording, when it is read
      const auto it = recording->find(std::string(value));
      if (it == recording->end()) {
        std::string have;
        for (const auto& [name, x] : *recording) have += (have.empty() ? "" : ", ") + name;
        throw MissingRecordingValue("parameter " + p.key + " names the recording value '" + std::string(value) +
                                    "', which the recording does not have (it has: " + (have.empty() ? "none" : have) +
                                    ")");
      }
      v = it->second;
      if (!(v > 0.0))
        throw std::invalid_argument("parameter " + p.key + " from the recording value " + std::string(value) +
                                    " must be positive, got " + std::to_string(v));
    } else if (p.unit == "bool") {
      if (value == "true" || value == "1")
        v = 1.0;
      else if (value == "false" || value == "0")
        v = 0.0;
      else
        throw std::invalid_argument("parameter " + p.key + " takes true or false, got '" + std::string(value) + "'");
    } else {
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
      if (ec != std::errc() || ptr != value.data() + value.size() || !std::isfinite(v))
        throw std::invalid_argument("parameter " + p.key + " needs a number in " + p.unit + ", got '" +
                                    std::string(value) + "'");
      if (v < 0.0)
        throw std::invalid_argument("parameter " + p.key + " must not be negative, got " + std::string(value));
      if (p.unit == "samples" && (v < 1.0 || v != std::floor(v)))
        throw std::invalid_argument("parameter " + p.key + " needs a whole number of samples >= 1, got " +
                                    std::string(value));
    }
    a.set_parameter(p.key, v * p.to_si);
    return;
  }
  std::string keys;
  for (const auto& p : a.parameters()) keys += (keys.empty() ? "" : ", ") + p.key;
  throw std::invalid_argument("unknown parameter '" + std::string(key) + "' for " + a.id() + " (known: " + keys + ")");
}

namespace {
bool declares(const engine::Algorithm& a, std::string_view key) {
  for (const auto& p : a.parameters())
    if (p.key == key) return true;
  return false;
}

/// Every parameter key of the registry, gathered once (the sweep applies a format's defaults to
/// every walk and algorithm).
bool some_algorithm_declares(std::string_view key) {
  static const std::set<std::string, std::less<>> keys = [] {
    std::set<std::string, std::less<>> out;
    for (auto make : engine::algorithm_factories())
      for (const auto& p : make()->parameters()) out.insert(p.key);
    return out;
  }();
  return keys.find(key) != keys.end();
}
}  // namespace

bool is_recording_fact(std::string_view key) {
  return key == "dt" || key == "time.use_timestamps" || key == "alignment.seconds";
}

SettingNotes apply_format_settings(engine::Algorithm& a, const datasets::CsvFormat& format) {
  SettingNotes notes;
  for (const auto& [key, value] : format.algorithm_settings) {
    // A format's defaults serve every algorithm; one this algorithm lacks (XIO has no alignment)
    // is named, not applied, when another registered algorithm declares it; one none declares
    // is a typo.
    if (!declares(a, key) && (some_algorithm_declares(key) || is_recording_fact(key))) {
      if (!(is_recording_fact(key) && a.reads_recording_facts()))
        notes.push_back((format.name.empty() ? std::string("the recording's settings") : "format " + format.name) +
                        ": " + key + " = " + value + " not applied: " + a.id() + " has no such parameter");
      continue;
    }
    try {
      set_field_parameter(a, key, value);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("format " + format.name + ": " + e.what());
    }
  }
  return notes;
}

void apply_assignment(engine::Algorithm& a, std::string_view assignment, const RecordingValues* recording) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw std::invalid_argument("--set needs key=value, got '" + std::string(assignment) + "'");
  set_field_parameter(a, assignment.substr(0, eq), assignment.substr(eq + 1), recording);
}

}  // namespace pdr::experiments
