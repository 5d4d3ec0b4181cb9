#pragma once
// A MATLAB v5 file read through libmatio, its byte layout checked first (datasets/formats/mat_layout.hpp): open once, read named
// variables checked for shape, type and finiteness. Every problem is an InputError naming the
// file and the variable (line 0: a MAT file has no lines).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pdr::datasets {

/// A real 2-D numeric matrix, row-major (MAT files store columns first; converted on read).
struct MatMatrix {
  std::size_t rows = 0, cols = 0;
  std::vector<double> data;
  double operator()(std::size_t r, std::size_t c) const { return data[r * cols + c]; }
};

class MatFile {
 public:
  /// Opens for reading; InputError when the file is missing or not a MAT file matio can read.
  explicit MatFile(std::string path);
  ~MatFile();
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  const std::string& path() const { return path_; }
  /// Whether a variable of this name exists (reads only its header).
  bool has(const std::string& name) const;
  /// A real double matrix, every value finite; `cols`/`rows` when given must match exactly.
  MatMatrix read_matrix(const std::string& name, std::optional<std::size_t> rows = std::nullopt,
                        std::optional<std::size_t> cols = std::nullopt) const;
  /// A 1 x N or N x 1 vector of any integer class (or logical); N given must match.
  std::vector<std::int64_t> read_integer_vector(const std::string& name,
                                                std::optional<std::size_t> length = std::nullopt) const;
  /// A 1 x N or N x 1 real double vector, every value finite.
  std::vector<double> read_vector(const std::string& name, std::optional<std::size_t> length = std::nullopt) const;
  /// A 1 x 1 real double, finite.
  double read_scalar(const std::string& name) const;
  /// A character array (one row) as UTF-8/ASCII text.
  std::string read_string(const std::string& name) const;

 private:
  struct Handle;
  std::string path_;
  std::unique_ptr<Handle> h_;
};

}  // namespace pdr::datasets
