#pragma once
// SHA-256 (FIPS 180-4) of bytes and of files, by OpenSSL's libcrypto (EVP API). A file is read
// in chunks, so a dataset file of hundreds of MB is never held in memory whole.
#include <cstdint>
#include <string>
#include <string_view>

namespace pdr::datasets {

/// The SHA-256 of `bytes` as 64 lower-case hex digits.
std::string sha256_hex(std::string_view bytes);

struct FileDigest {
  std::uintmax_t bytes = 0;  ///< the file's size, counted while reading
  std::string sha256;        ///< 64 lower-case hex digits
};

/// Size and SHA-256 of the file at `path`, read in chunks. A file that cannot be opened (missing,
/// no permission, a folder) or read: InputError naming the path and the system's reason.
FileDigest sha256_file(const std::string& path);

/// True for 64 hex digits (either case), the form of a SHA-256 in a description.
bool is_sha256_hex(std::string_view text);

}  // namespace pdr::datasets
