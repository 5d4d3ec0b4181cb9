#pragma once
// Algorithm parameter files (configs/algorithms.yaml): values in field units, one map per
// registered algorithm id plus `common` for keys every algorithm shares. Converted to SI
// through set_field_parameter, the one place units are converted.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "engine/algorithm.hpp"
#include "experiments/algorithm_config.hpp"

namespace pdr::experiments {

struct ParamAssignment {
  std::string key;    ///< dotted parameter key, e.g. "stance.gyro_threshold"
  std::string value;  ///< as written, in the field unit
  std::size_t line = 0;
};

struct AlgorithmParamFile {
  std::string path;
  std::vector<ParamAssignment> common;
  std::map<std::string, std::vector<ParamAssignment>> per_algorithm;
};

/// Parses and validates (known ids, known keys, valid values); throws datasets::InputError
/// naming file:line.
AlgorithmParamFile load_algorithm_params(const std::string& path);
AlgorithmParamFile parse_algorithm_params(const std::string& text, const std::string& path);

/// Applies `common` (keys the algorithm has) and then the algorithm's own section; each common
/// key the algorithm lacks comes back as a note naming file:line (SettingNotes).
SettingNotes apply_algorithm_params(engine::Algorithm& a, const AlgorithmParamFile& file);

}  // namespace pdr::experiments
