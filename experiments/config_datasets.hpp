#pragma once
// The `datasets:` section of a sweep config (config.hpp): each entry read into a DatasetSpec,
// with its files found and checked (a catalog name, a description file, a simulated, real,
// emulated or files dataset); errors are datasets::InputError naming file:line.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>

#include "experiments/config.hpp"

namespace pdr::experiments {

class YamlReader;

/// The folder relative paths of a config resolve against: the nearest one above it holding
/// .git, else the config's own folder.
std::filesystem::path project_root(const std::filesystem::path& config_file);

/// One entry of `datasets:`; `root` from project_root, `data_dir` is --data, `data_root` the
/// catalog's data root.
DatasetSpec read_dataset(const YamlReader& r, const YAML::Node& n, const std::filesystem::path& root,
                         const std::optional<std::string>& data_dir, const std::string& data_root);

}  // namespace pdr::experiments
