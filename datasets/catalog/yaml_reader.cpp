#include "datasets/catalog/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pdr::experiments {

YamlReader::YamlReader(std::string file, const std::string& text) : file_(std::move(file)) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines_.push_back(l);
}

YAML::Node YamlReader::load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail_line(e.mark.line >= 0 ? static_cast<std::size_t>(e.mark.line) + 1 : 0, "not valid YAML: " + e.msg);
  }
}

void YamlReader::keys(const YAML::Node& n, const std::string& what, std::initializer_list<const char*> allowed) const {
  if (!n.IsMap()) fail(n, what + " must be a map of key: value");
  for (const auto& kv : n) {
    const auto key = as<std::string>(kv.first, what + ": a key");  // a map or list as a key is refused, not thrown
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      fail(kv.first, "unknown key '" + key + "' in " + what + " (allowed: " + list + ")");
    }
  }
}

double YamlReader::positive(const YAML::Node& n, const std::string& what) const {
  const auto v = as<double>(n, what);
  if (!(v > 0.0) || !std::isfinite(v)) fail(n, what + " must be a positive number, got " + n.Scalar());
  return v;
}

std::size_t YamlReader::count(const YAML::Node& n, const std::string& what) const {
  const auto v = as<long long>(n, what);
  if (v < 0) fail(n, what + " must not be negative");
  return static_cast<std::size_t>(v);
}

std::string YamlReader::unit_comment(const YAML::Node& n) const {
  const auto line = line_of(n);
  if (line == 0 || line > lines_.size()) return {};
  const auto& l = lines_[line - 1];
  const auto hash = l.find(" #");
  if (hash == std::string::npos) return {};
  std::istringstream rest(l.substr(hash + 2));
  std::string unit;
  rest >> unit;
  return unit;
}

}  // namespace pdr::experiments
