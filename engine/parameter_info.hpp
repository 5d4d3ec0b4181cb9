#pragma once
// How an algorithm describes one tunable field to the config layer.
#include <string>

namespace pdr::engine {

/// A tunable parameter as the config layer sees it. Values inside the engine are SI; the
/// config files use `unit` and multiply by `to_si` in their one loader.
struct ParameterInfo {
  std::string key;    ///< e.g. "stance.gyro_threshold"
  std::string unit;   ///< field unit written in configs, e.g. "deg/s"
  double to_si = 1.0; ///< SI value = field value * to_si
  std::string doc;
  double value_si = 0.0;  ///< current value [SI]
};

}  // namespace pdr::engine
