#include "datasets/file_digest.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <openssl/evp.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "datasets/input_error.hpp"

namespace pdr::datasets {

namespace {

struct CtxFree {
  void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};
using Ctx = std::unique_ptr<EVP_MD_CTX, CtxFree>;

Ctx start() {
  Ctx ctx(EVP_MD_CTX_new());
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("OpenSSL: cannot start a SHA-256 digest");
  return ctx;
}

void update(EVP_MD_CTX* ctx, const void* data, std::size_t n) {
  if (EVP_DigestUpdate(ctx, data, n) != 1) throw std::runtime_error("OpenSSL: SHA-256 update failed");
}

std::string finish(EVP_MD_CTX* ctx) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int len = 0;
  if (EVP_DigestFinal_ex(ctx, md.data(), &len) != 1 || len != 32)
    throw std::runtime_error("OpenSSL: SHA-256 final failed");
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  out.reserve(64);
  for (unsigned int i = 0; i < len; ++i) {
    out.push_back(kHex[md[i] >> 4]);
    out.push_back(kHex[md[i] & 0xf]);
  }
  return out;
}

/// Closes the descriptor on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string sha256_hex(std::string_view bytes) {
  const auto ctx = start();
  update(ctx.get(), bytes.data(), bytes.size());
  return finish(ctx.get());
}

FileDigest sha256_file(const std::string& path) {
  // O_NONBLOCK: opening a FIFO for reading would wait for a writer; on a regular file it is a no-op.
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (f.fd < 0) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) throw InputError(path, 0, std::string("cannot stat: ") + std::strerror(errno));
  // Only regular files: a folder's read() fails, a FIFO or device never ends.
  if (!S_ISREG(st.st_mode))
    throw InputError(path, 0, S_ISDIR(st.st_mode) ? "is a folder, not a file" : "is not a regular file");
  const auto ctx = start();
  std::vector<char> chunk(std::size_t{1} << 20);  // 1 MiB: few system calls, little memory
  FileDigest out;
  while (true) {
    const auto n = ::read(f.fd, chunk.data(), chunk.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(path, 0, std::string("read error: ") + std::strerror(errno));
    }
    if (n == 0) break;
    update(ctx.get(), chunk.data(), static_cast<std::size_t>(n));
    out.bytes += static_cast<std::uintmax_t>(n);
  }
  out.sha256 = finish(ctx.get());
  return out;
}

bool is_sha256_hex(std::string_view text) {
  if (text.size() != 64) return false;
  for (const char c : text)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'))) return false;
  return true;
}

}  // namespace pdr::datasets
