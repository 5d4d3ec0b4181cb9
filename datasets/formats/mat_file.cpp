#include "datasets/formats/mat_file.hpp"

#include <matio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "datasets/input_error.hpp"
#include "datasets/formats/mat_layout.hpp"

namespace pdr::datasets {

namespace {

// matio reports problems through a global log function that prints to stderr; pdrbench
// reports them itself (as InputError), so matio's own messages are silenced once.
void quiet_log(int, char*) {}
void silence_matio() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("pdrbench", quiet_log); });
}

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarDeleter>;

std::string shape_text(const matvar_t& v) {
  std::string s;
  for (int d = 0; d < v.rank; ++d) s += (d ? " x " : "") + std::to_string(v.dims[d]);
  return s.empty() ? "no dimensions" : s;
}

const char* class_name(matio_classes c) {
  switch (c) {
    case MAT_C_DOUBLE:
      return "double";
    case MAT_C_SINGLE:
      return "single";
    case MAT_C_INT8:
      return "int8";
    case MAT_C_UINT8:
      return "uint8";
    case MAT_C_INT16:
      return "int16";
    case MAT_C_UINT16:
      return "uint16";
    case MAT_C_INT32:
      return "int32";
    case MAT_C_UINT32:
      return "uint32";
    case MAT_C_INT64:
      return "int64";
    case MAT_C_UINT64:
      return "uint64";
    case MAT_C_CHAR:
      return "char";
    case MAT_C_CELL:
      return "cell";
    case MAT_C_STRUCT:
      return "struct";
    case MAT_C_SPARSE:
      return "sparse";
    case MAT_C_EMPTY:
      return "empty";
    default:
      return "other";
  }
}

template <class T>
std::vector<std::int64_t> widen(const void* data, std::size_t n) {
  const auto* p = static_cast<const T*>(data);
  std::vector<std::int64_t> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (std::is_same_v<T, std::uint64_t>) {
      if (p[i] > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) throw std::overflow_error("");
    }
    out[i] = static_cast<std::int64_t>(p[i]);
  }
  return out;
}

}  // namespace

struct MatFile::Handle {
  mat_t* mat = nullptr;
  std::uintmax_t file_bytes = 0;
  ~Handle() {
    if (mat) Mat_Close(mat);
  }
};

MatFile::MatFile(std::string path) : path_(std::move(path)), h_(std::make_unique<Handle>()) {
  silence_matio();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path_, ec)) throw InputError(path_, 0, "cannot open: no such file");
  std::ifstream in(path_, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && !in) throw InputError(path_, 0, "cannot read the file");
  h_->file_bytes = bytes.size();
  // libmatio reads what a truncated or damaged file still holds without a word: the layout is
  // checked first, so matio only ever reads whole, consistent variables.
  (void)check_mat_layout(path_, bytes);
  h_->mat = Mat_Open(path_.c_str(), MAT_ACC_RDONLY);
  if (!h_->mat) throw InputError(path_, 0, "not a MAT file libmatio can read");
}

MatFile::~MatFile() = default;

namespace {

// Reads one variable fully after checking its header: present, real, not sparse, 2-D, of a
// size the file can hold (a corrupt header must not make matio allocate gigabytes).
Var read_var(mat_t* mat, const std::string& file, std::uintmax_t file_bytes, const std::string& name) {
  Var info(Mat_VarReadInfo(mat, name.c_str()));
  if (!info) throw InputError(file, 0, "variable '" + name + "' is missing");
  if (info->rank != 2)
    throw InputError(file, 0,
                     "variable '" + name + "' has " + std::to_string(info->rank) + " dimensions, expected a 2-D array");
  if (info->isComplex) throw InputError(file, 0, "variable '" + name + "' is complex, expected real values");
  // zlib expands at most ~1032:1; uncompressed data cannot exceed the file.
  const double elements = static_cast<double>(info->dims[0]) * static_cast<double>(info->dims[1]);
  if (elements * 8.0 > 1100.0 * static_cast<double>(file_bytes) + 4096.0)
    throw InputError(file, 0,
                     "variable '" + name + "' claims " + shape_text(*info) + " elements, more than the file can hold");
  Var v(Mat_VarRead(mat, name.c_str()));
  if (!v) throw InputError(file, 0, "variable '" + name + "' cannot be read (corrupt data)");
  if (v->rank != 2 || v->dims[0] != info->dims[0] || v->dims[1] != info->dims[1] || v->isComplex)
    throw InputError(file, 0, "variable '" + name + "' changed shape while being read (corrupt header)");
  const std::size_t n = v->dims[0] * v->dims[1];
  if (n > 0 && v->data == nullptr) throw InputError(file, 0, "variable '" + name + "' has no data");
  if (n > 0 && v->nbytes < n * static_cast<std::size_t>(v->data_size))
    throw InputError(file, 0, "variable '" + name + "' holds fewer values than its shape " + shape_text(*v));
  return v;
}

void check_double(const matvar_t& v, const std::string& file, const std::string& name) {
  if (v.class_type != MAT_C_DOUBLE || v.data_type != MAT_T_DOUBLE || v.data_size != 8)
    throw InputError(file, 0, "variable '" + name + "' is " + class_name(v.class_type) + ", expected double");
}

std::size_t vector_length(const matvar_t& v, const std::string& file, const std::string& name,
                          std::optional<std::size_t> length) {
  if (v.dims[0] != 1 && v.dims[1] != 1)
    throw InputError(file, 0, "variable '" + name + "' is " + shape_text(v) + ", expected a vector (1 x N)");
  const std::size_t n = v.dims[0] * v.dims[1];
  if (length && n != *length)
    throw InputError(
        file, 0, "variable '" + name + "' has " + std::to_string(n) + " values, expected " + std::to_string(*length));
  return n;
}

}  // namespace

bool MatFile::has(const std::string& name) const { return Var(Mat_VarReadInfo(h_->mat, name.c_str())) != nullptr; }

MatMatrix MatFile::read_matrix(const std::string& name, std::optional<std::size_t> rows,
                               std::optional<std::size_t> cols) const {
  const Var v = read_var(h_->mat, path_, h_->file_bytes, name);
  check_double(*v, path_, name);
  MatMatrix m{v->dims[0], v->dims[1], {}};
  if ((rows && m.rows != *rows) || (cols && m.cols != *cols))
    throw InputError(path_, 0,
                     "variable '" + name + "' is " + shape_text(*v) + ", expected " +
                         (rows ? std::to_string(*rows) : std::string("N")) + " x " +
                         (cols ? std::to_string(*cols) : std::string("M")));
  const auto* p = static_cast<const double*>(v->data);
  m.data.resize(m.rows * m.cols);
  for (std::size_t c = 0; c < m.cols; ++c)
    for (std::size_t r = 0; r < m.rows; ++r) {
      const double x = p[c * m.rows + r];  // column-major in the file
      if (!std::isfinite(x))
        throw InputError(path_, 0,
                         "variable '" + name + "' has a non-finite value at row " + std::to_string(r + 1) +
                             ", column " + std::to_string(c + 1));
      m.data[r * m.cols + c] = x;
    }
  return m;
}

std::vector<double> MatFile::read_vector(const std::string& name, std::optional<std::size_t> length) const {
  const auto m = read_matrix(name);
  if (m.rows != 1 && m.cols != 1)
    throw InputError(path_, 0,
                     "variable '" + name + "' is " + std::to_string(m.rows) + " x " + std::to_string(m.cols) +
                         ", expected a vector (1 x N)");
  if (length && m.data.size() != *length)
    throw InputError(path_, 0,
                     "variable '" + name + "' has " + std::to_string(m.data.size()) + " values, expected " +
                         std::to_string(*length));
  return m.data;
}

double MatFile::read_scalar(const std::string& name) const {
  const auto m = read_matrix(name);
  if (m.rows != 1 || m.cols != 1)
    throw InputError(path_, 0,
                     "variable '" + name + "' is " + std::to_string(m.rows) + " x " + std::to_string(m.cols) +
                         ", expected a scalar (1 x 1)");
  return m.data[0];
}

std::vector<std::int64_t> MatFile::read_integer_vector(const std::string& name,
                                                       std::optional<std::size_t> length) const {
  const Var v = read_var(h_->mat, path_, h_->file_bytes, name);
  const std::size_t n = vector_length(*v, path_, name, length);
  const auto bad_type = [&] {
    return InputError(path_, 0,
                      "variable '" + name + "' is " + class_name(v->class_type) + ", expected an integer type");
  };
  try {
    switch (v->class_type) {  // matio stores the data in the class's own type
      case MAT_C_INT8:
        if (v->data_type == MAT_T_INT8) return widen<std::int8_t>(v->data, n);
        break;
      case MAT_C_UINT8:
        if (v->data_type == MAT_T_UINT8) return widen<std::uint8_t>(v->data, n);
        break;
      case MAT_C_INT16:
        if (v->data_type == MAT_T_INT16) return widen<std::int16_t>(v->data, n);
        break;
      case MAT_C_UINT16:
        if (v->data_type == MAT_T_UINT16) return widen<std::uint16_t>(v->data, n);
        break;
      case MAT_C_INT32:
        if (v->data_type == MAT_T_INT32) return widen<std::int32_t>(v->data, n);
        break;
      case MAT_C_UINT32:
        if (v->data_type == MAT_T_UINT32) return widen<std::uint32_t>(v->data, n);
        break;
      case MAT_C_INT64:
        if (v->data_type == MAT_T_INT64) return widen<std::int64_t>(v->data, n);
        break;
      case MAT_C_UINT64:
        if (v->data_type == MAT_T_UINT64) return widen<std::uint64_t>(v->data, n);
        break;
      default:
        break;
    }
  } catch (const std::overflow_error&) {
    throw InputError(path_, 0, "variable '" + name + "' has a value beyond the int64 range");
  }
  throw bad_type();
}

std::string MatFile::read_string(const std::string& name) const {
  const Var v = read_var(h_->mat, path_, h_->file_bytes, name);
  if (v->class_type != MAT_C_CHAR)
    throw InputError(path_, 0,
                     "variable '" + name + "' is " + class_name(v->class_type) + ", expected a character array");
  if (v->dims[0] > 1)
    throw InputError(path_, 0, "variable '" + name + "' is " + shape_text(*v) + ", expected one row of text");
  const std::size_t n = v->dims[0] * v->dims[1];
  std::string out;
  if (v->data_size == 1) {
    out.assign(static_cast<const char*>(v->data), n);
  } else if (v->data_size == 2) {  // UTF-16 code units: pdrbench's names are ASCII
    const auto* p = static_cast<const std::uint16_t*>(v->data);
    for (std::size_t i = 0; i < n; ++i) out += p[i] < 128 ? static_cast<char>(p[i]) : '?';
  } else {
    throw InputError(path_, 0, "variable '" + name + "' has " + std::to_string(v->data_size) + "-byte characters");
  }
  return out;
}

}  // namespace pdr::datasets
