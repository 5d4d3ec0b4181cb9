#include "experiments/shipped_configs.hpp"

#ifndef PDR_SOURCE_CONFIGS_DIR
#define PDR_SOURCE_CONFIGS_DIR ""
#endif

namespace pdr::experiments {

namespace fs = std::filesystem;

fs::path shipped_configs_dir() {
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "pdrbench" / "configs";
    if (fs::is_directory(installed, ec)) return installed;
  }
  const fs::path source(PDR_SOURCE_CONFIGS_DIR);
  if (!source.empty() && fs::is_directory(source, ec)) return source;
  return {};
}

std::string resolve_config(const std::string& name) {
  std::error_code ec;
  const fs::path p(name);
  if (fs::exists(p, ec) || p.has_parent_path()) return name;
  const auto dir = shipped_configs_dir();
  if (!dir.empty() && fs::is_regular_file(dir / p, ec)) return (dir / p).string();
  return name;
}

}  // namespace pdr::experiments
