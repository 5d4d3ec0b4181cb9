#pragma once
// The `algorithms:` section of a sweep config (config.hpp): an entry with its parameters in field
// units, or a grid expanded into one entry per value (with the metric its best-value table
// minimises); errors are datasets::InputError naming file:line.
#include <yaml-cpp/yaml.h>

#include <vector>

#include "experiments/config.hpp"

namespace pdr::experiments {

class YamlReader;

/// One entry of `algorithms:`, a grid expanded.
std::vector<AlgorithmSpec> read_algorithm(const YamlReader& r, const YAML::Node& n);

}  // namespace pdr::experiments
