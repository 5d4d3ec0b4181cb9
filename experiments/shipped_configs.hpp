#pragma once
// Where pdrbench finds the configs it ships (the sweeps and configs/datasets/*.yaml): beside
// its executable when installed (cmake --install: P/bin/pdrbench and P/share/pdrbench/configs),
// else the source tree's configs/ that a binary in the build tree was built from.
#include <filesystem>
#include <string>

namespace pdr::experiments {

/// <folder of the running executable>/../share/pdrbench/configs if it exists, else the source
/// tree's configs/ if it exists, else empty.
std::filesystem::path shipped_configs_dir();

/// `name` when it names an existing file or has a folder part; a bare file name that is not in
/// the working folder is looked up in shipped_configs_dir() (`pdrbench run paper.yaml` from
/// anywhere). Unresolved names come back unchanged, for the loader to report.
std::string resolve_config(const std::string& name);

}  // namespace pdr::experiments
