#pragma once
// How an algorithm describes one tunable field to the config layer.
#include <string>
#include <vector>

namespace pdr::engine {

/// kNumber: a value in `unit` (SI = value * to_si), set through Algorithm::set_parameter.
/// kChoice: one of `choices` (e.g. stance.detector), kName: free text naming something of the
/// recording (e.g. stance.labels); both set through Algorithm::set_text_parameter.
enum class ParameterType { kNumber, kChoice, kName };

/// A tunable parameter as the config layer sees it. Values inside the engine are SI; the
/// config files use `unit` and multiply by `to_si` in their one loader.
struct ParameterInfo {
  std::string key;     ///< e.g. "stance.gyro_threshold"
  std::string unit;    ///< field unit written in configs, e.g. "deg/s"
  double to_si = 1.0;  ///< SI value = field value * to_si
  std::string doc;
  double value_si = 0.0;  ///< current value [SI] (kNumber)
  ParameterType type = ParameterType::kNumber;
  std::vector<std::string> choices{};  ///< kChoice: the accepted values
  std::string text{};                  ///< kChoice, kName: the current value
  /// kNumber only: the value may instead name a number stored with the recording (e.g.
  /// stance.threshold=G_shoe_opt), resolved per recording by the config layer.
  bool from_recording = false;
  /// Units a config comment may write beside the value besides `unit` (a threshold whose unit
  /// depends on the detector: "1", "rad^2/s^2", ...).
  std::vector<std::string> other_units{};
};

}  // namespace pdr::engine
