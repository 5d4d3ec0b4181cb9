#pragma once
// Reading validated YAML: every problem becomes a datasets::InputError naming file and line.
// Shared by the sweep config, format description and algorithm parameter loaders.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <vector>

#include "datasets/input_error.hpp"

namespace pdr::experiments {

class YamlReader {
 public:
  /// `text` is kept line by line for unit comments ("0.6 # rad/s").
  explicit YamlReader(std::string file, const std::string& text = {});

  /// Parses `text`; a syntax error names its line.
  YAML::Node load(const std::string& text) const;

  static std::size_t line_of(const YAML::Node& n) {
    return n.Mark().line >= 0 ? static_cast<std::size_t>(n.Mark().line) + 1 : 0;
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& problem) const {
    throw datasets::InputError(file_, line_of(n), problem);
  }
  [[noreturn]] void fail_line(std::size_t line, const std::string& problem) const {
    throw datasets::InputError(file_, line, problem);
  }
  /// Requires a map whose keys are all in `allowed` (a list or map used as a key is refused).
  void keys(const YAML::Node& n, const std::string& what, std::initializer_list<const char*> allowed) const;

  template <class T>
  T as(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, what + " must be a single value");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, what + ": cannot read '" + n.Scalar() + "'");
    }
  }
  double positive(const YAML::Node& n, const std::string& what) const;
  std::size_t count(const YAML::Node& n, const std::string& what) const;  ///< a whole number >= 0

  /// The unit written in the comment of the value's line ("0.6 # rad/s" -> "rad/s"), if any.
  std::string unit_comment(const YAML::Node& n) const;
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
};

}  // namespace pdr::experiments
