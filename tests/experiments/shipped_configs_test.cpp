#include "experiments/shipped_configs.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

using pdr::experiments::resolve_config;
using pdr::experiments::shipped_configs_dir;

TEST_CASE("shipped configs: a build-tree binary finds the source tree's configs") {
  // the test executable lies in the build tree, with no share/pdrbench/configs beside it
  CHECK(std::filesystem::equivalent(shipped_configs_dir(), std::string(PDR_SOURCE_DIR) + "/configs"));
}

TEST_CASE("shipped configs: bare names resolve there, paths and unknown names stay as given") {
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(std::filesystem::temp_directory_path());
  CHECK(std::filesystem::equivalent(resolve_config("paper.yaml"), std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml"));
  CHECK(resolve_config("./paper.yaml") == "./paper.yaml");  // a folder part: the user's own path
  CHECK(resolve_config("no-such-config.yaml") == "no-such-config.yaml");
  std::filesystem::current_path(cwd);
}
