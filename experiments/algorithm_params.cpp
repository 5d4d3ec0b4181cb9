#include "experiments/algorithm_params.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"
#include "engine/registry.hpp"
#include "experiments/algorithm_config.hpp"
#include "datasets/catalog/yaml_reader.hpp"

namespace pdr::experiments {

namespace {
using datasets::InputError;

std::size_t line_of(const YAML::Node& n) { return YamlReader::line_of(n); }

// Nested maps flatten to dotted keys: {stance: {window: 10}} == {stance.window: 10}.
void flatten(const YamlReader& r, const YAML::Node& node, const std::string& prefix,
             std::vector<ParamAssignment>& out) {
  if (!node.IsMap()) r.fail(node, "expected a map of parameter: value");
  for (const auto& kv : node) {
    const std::string key = prefix + r.as<std::string>(kv.first, "a parameter key");
    if (kv.second.IsMap()) {
      flatten(r, kv.second, key + ".", out);
    } else if (kv.second.IsScalar()) {
      out.push_back({key, kv.second.Scalar(), line_of(kv.first)});
    } else {
      r.fail(kv.second, "parameter " + key + " needs a single value");
    }
  }
}

void apply(engine::Algorithm& a, const ParamAssignment& p, const std::string& path) {
  try {
    set_field_parameter(a, p.key, p.value);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, p.line, e.what());
  }
}

bool has_key(const engine::Algorithm& a, const std::string& key) {
  for (const auto& info : a.parameters())
    if (info.key == key) return true;
  return false;
}
}  // namespace

AlgorithmParamFile parse_algorithm_params(const std::string& text, const std::string& path) {
  const YamlReader r(path);
  const YAML::Node root = r.load(text);
  AlgorithmParamFile file;
  file.path = path;
  if (root.IsNull()) return file;
  if (!root.IsMap()) throw InputError(path, line_of(root), "expected a map of algorithm ids");
  for (const auto& kv : root) {
    const std::string id = r.as<std::string>(kv.first, "an algorithm id");
    std::vector<ParamAssignment> params;
    if (!kv.second.IsNull()) flatten(r, kv.second, "", params);
    if (id == "common") {
      for (const auto& p : params) {  // a common key must mean something to some algorithm
        bool used = false;
        for (auto make : engine::algorithm_factories()) {
          auto a = make();
          if (has_key(*a, p.key)) {
            apply(*a, p, path);
            used = true;
          }
        }
        if (!used) throw InputError(path, p.line, "unknown parameter '" + p.key + "' (no registered algorithm has it)");
      }
      file.common = std::move(params);
      continue;
    }
    auto a = engine::make_algorithm(id);
    if (!a) {
      try {
        make_algorithm_or_throw(id);
      } catch (const std::invalid_argument& e) {
        throw InputError(path, line_of(kv.first), e.what());
      }
    }
    for (const auto& p : params) apply(*a, p, path);  // validates key and value now
    file.per_algorithm[id] = std::move(params);
  }
  return file;
}

AlgorithmParamFile load_algorithm_params(const std::string& path) {
  return parse_algorithm_params(datasets::read_text_file(path), path);
}

SettingNotes apply_algorithm_params(engine::Algorithm& a, const AlgorithmParamFile& file) {
  SettingNotes notes;
  for (const auto& p : file.common) {
    if (has_key(a, p.key))
      apply(a, p, file.path);
    else  // a recording fact included: the recording's own value reaches an algorithm that reads facts
      notes.push_back("parameter file " + file.path + ":" + std::to_string(p.line) + ": " + p.key + " = " + p.value +
                      " not applied: " + a.id() + " has no such parameter");
  }
  if (auto it = file.per_algorithm.find(a.id()); it != file.per_algorithm.end())
    for (const auto& p : it->second) apply(a, p, file.path);
  return notes;
}

}  // namespace pdr::experiments
