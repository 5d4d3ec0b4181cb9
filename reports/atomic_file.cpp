#include "reports/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace pdr::reports {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& step, int err) {
  throw std::runtime_error("cannot write " + path + ": " + step + ": " + std::strerror(err));
}

// Writes the temporary file `tmp` for `path`; on any failure removes it and throws.
void write_temporary(const std::string& tmp, const std::string& path, std::string_view content) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create " + tmp, errno);
  const auto abandon = [&](const std::string& step, int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail(path, step, err);
  };
  for (std::size_t done = 0; done < content.size();) {
    const ::ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      abandon("error after " + std::to_string(done) + " of " + std::to_string(content.size()) + " bytes",
              n < 0 ? errno : EIO);
    done += static_cast<std::size_t>(n);
  }
  // A full disk can surface only when the data reach it (delayed allocation) or at close.
  if (::fsync(fd) != 0) abandon("cannot flush to disk", errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    fail(path, "error on close", err);
  }
}

}  // namespace

FileSet::~FileSet() {
  for (const auto& [tmp, target] : pending_) ::unlink(tmp.c_str());
}

void FileSet::add(const std::string& path, std::string_view content) {
  // The pid keeps concurrent writers (shards sharing a folder by mistake) from clobbering the
  // same temporary file.
  std::string tmp = path + ".tmp." + std::to_string(::getpid());
  write_temporary(tmp, path, content);
  pending_.emplace_back(std::move(tmp), path);
}

void FileSet::commit() {
  std::error_code ec;
  for (const auto& [tmp, target] : pending_)  // before any rename: all the files or none
    if (std::filesystem::is_directory(target, ec))
      throw std::runtime_error("cannot write " + target + ": it is a folder");
  while (!pending_.empty()) {
    const auto& [tmp, target] = pending_.front();
    if (std::rename(tmp.c_str(), target.c_str()) != 0) fail(target, "cannot rename " + tmp, errno);
    pending_.erase(pending_.begin());
  }
}

void write_file_atomic(const std::string& path, std::string_view content) {
  FileSet set;
  set.add(path, content);
  set.commit();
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
