#include "reports/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace pdr::reports {

void write_file_atomic(const std::string& path, std::string_view content) {
  // The pid keeps concurrent writers (shards sharing a folder by mistake) from clobbering the
  // same temporary file.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path + " (cannot create " + tmp + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw std::runtime_error("error while writing " + path);
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

void ensure_writable_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::invalid_argument("output folder " + dir + " cannot be created: " + ec.message());
  if (!std::filesystem::is_directory(dir)) throw std::invalid_argument("output path " + dir + " is not a folder");
  const std::string probe = (std::filesystem::path(dir) / (".pdrbench-probe." + std::to_string(::getpid()))).string();
  {
    std::ofstream out(probe);
    if (!out) throw std::invalid_argument("output folder " + dir + " is not writable");
  }
  std::remove(probe.c_str());
}

}  // namespace pdr::reports
