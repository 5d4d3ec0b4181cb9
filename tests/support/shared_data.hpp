#pragma once
// Locating ../shared (spec and real walks) from tests; a missing file fails with a clear message.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace pdr::test {

/// PDR_SHARED_DIR from the environment, else the path CMake baked in.
inline std::string shared_dir() {
  if (const char* env = std::getenv("PDR_SHARED_DIR")) return env;
  return PDR_SHARED_DIR;
}

/// Full path of a file under shared/; FAILs the test when it is missing.
inline std::string shared_file(const std::string& relative) {
  const std::string path = shared_dir() + "/" + relative;
  if (!std::filesystem::exists(path))
    FAIL("shared data missing: " << path
                                 << " (set PDR_SHARED_DIR to the shared/ folder, or exclude tests tagged [shared])");
  return path;
}

}  // namespace pdr::test
