#pragma once
// Output files are written whole or not at all: a temporary file beside each target, every
// step checked (create, write, flush to disk, close), then renamed. A failure names the path and
// removes the temporary files, so none survives.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pdr::reports {

/// Files that appear together: add() writes each to a temporary file beside its target,
/// commit() checks that no target is a folder and renames them all. Whatever is not committed
/// (an error, an exception) is removed by the destructor. Errors are std::runtime_error naming
/// the target path.
class FileSet {
 public:
  FileSet() = default;
  ~FileSet();
  FileSet(const FileSet&) = delete;
  FileSet& operator=(const FileSet&) = delete;

  void add(const std::string& path, std::string_view content);
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> pending_;  ///< temporary file, target
};

/// One file through a FileSet.
void write_file_atomic(const std::string& path, std::string_view content);

/// Creates `dir` (and parents) and proves it writable by creating and removing a file in it;
/// throws std::invalid_argument naming the directory otherwise. Called before any work starts.
void ensure_writable_dir(const std::string& dir);

}  // namespace pdr::reports
