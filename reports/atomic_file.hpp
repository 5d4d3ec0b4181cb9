#pragma once
// Output files are written whole or not at all: a temporary file beside the target, then rename.
#include <string>
#include <string_view>

namespace pdr::reports {

/// Writes `content` to `path` atomically; throws std::runtime_error naming the path on failure.
void write_file_atomic(const std::string& path, std::string_view content);

/// Creates `dir` (and parents) and proves it writable by creating and removing a file in it;
/// throws std::invalid_argument naming the directory otherwise. Called before any work starts.
void ensure_writable_dir(const std::string& dir);

}  // namespace pdr::reports
