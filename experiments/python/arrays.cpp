// Numpy views of the engine's memory and arrays in as numpy reads them.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

// ---- numpy views -------------------------------------------------------------------------

/// A read-only view of `count` rows of `cols` doubles starting at `first`, rows `row_bytes`
/// apart, kept alive by `owner`. cols 0: a 1-D array.
py::array view(const double* first, std::size_t count, std::size_t cols, std::size_t row_bytes, py::handle owner) {
  static const double kNone = 0.0;  // numpy needs a pointer even for zero rows
  if (count == 0) first = &kNone;
  const auto n = static_cast<py::ssize_t>(count), rb = static_cast<py::ssize_t>(row_bytes);
  py::array a = cols == 0 ? py::array(py::dtype::of<double>(), {n}, {rb}, first, owner)
                          : py::array(py::dtype::of<double>(), {n, static_cast<py::ssize_t>(cols)},
                                      {rb, static_cast<py::ssize_t>(sizeof(double))}, first, owner);
  a.attr("setflags")("write"_a = false);
  return a;
}

py::array vec3_view(const std::vector<engine::Vec3>& v, py::handle owner) {
  static_assert(sizeof(engine::Vec3) == 3 * sizeof(double), "Vec3 rows must be 3 packed doubles");
  return view(v.empty() ? nullptr : v.data()->data(), v.size(), 3, sizeof(engine::Vec3), owner);
}

/// Attitudes as a read-only (N, 3, 3) view: [k, i, j] = C[k](i, j) (Eigen stores columns first).
py::array mat3_view(const std::vector<engine::Mat3>& v, py::handle owner) {
  static_assert(sizeof(engine::Mat3) == 9 * sizeof(double), "Mat3 must be 9 packed doubles");
  static const double kNone = 0.0;
  constexpr auto d = static_cast<py::ssize_t>(sizeof(double));
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size()), py::ssize_t{3}, py::ssize_t{3}},
              {static_cast<py::ssize_t>(sizeof(engine::Mat3)), d, 3 * d}, v.empty() ? &kNone : v.data()->data(), owner);
  a.attr("setflags")("write"_a = false);
  return a;
}

/// Per-sample flags (1 = at rest) as a read-only bool view.
py::array flags_view(const std::vector<std::uint8_t>& v, py::handle owner) {
  static_assert(sizeof(bool) == sizeof(std::uint8_t));
  static const std::uint8_t kNone = 0;
  py::array a(py::dtype("bool"), {static_cast<py::ssize_t>(v.size())}, {py::ssize_t{1}}, v.empty() ? &kNone : v.data(),
              owner);
  a.attr("setflags")("write"_a = false);
  return a;
}

/// One input of shape (n,) or (n, 3) (cols 0 or 3) as np.asarray(x, dtype=float64) reads it (a
/// float64 array as it is); TypeError / ValueError naming it. `n`: the rows of `ref`.
py::array as_float64(const py::object& obj, const char* name, std::size_t cols, std::optional<py::ssize_t> n,
                     const char* ref) {
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(obj, "dtype"_a = "float64");
  } catch (py::error_already_set& e) {
    throw py::type_error(std::string(name) + " must be numbers that np.asarray(x, dtype=float64) reads, got " +
                         std::string(py::str(py::type::of(obj).attr("__name__"))) + " (" + e.what() + ")");
  }
  const std::string shape = cols == 0 ? "(N,)" : "(N, 3)";
  if (a.ndim() != (cols == 0 ? 1 : 2) || (cols != 0 && a.shape(1) != 3))
    throw py::value_error(std::string(name) + " must have shape " + shape + ", got " +
                          std::string(py::str(a.attr("shape"))));
  if (n && a.shape(0) != *n)
    throw py::value_error(std::string(name) + " has " + std::to_string(a.shape(0)) + " rows, " + ref + " has " +
                          std::to_string(*n));
  if (a.shape(0) == 0) throw py::value_error(std::string(name) + " is empty: a recording needs samples");
  return a;
}

/// A DataFrame's columns by name, in this order, as one object np.asarray reads; nullopt when
/// `frame` is not a DataFrame or lacks one of them.
std::optional<py::object> frame_columns(const py::object& frame, std::initializer_list<const char*> names) {
  if (!py::hasattr(frame, "columns") || !py::hasattr(frame, "loc")) return std::nullopt;
  py::list wanted;
  for (const char* c : names) {
    if (!frame.attr("columns").attr("__contains__")(c).cast<bool>()) return std::nullopt;
    wanted.append(c);
  }
  return frame[wanted];
}

[[noreturn]] void not_finite(const char* name, py::ssize_t row, int col, double v) {
  throw py::value_error(std::string(name) + "[" + std::to_string(row) + (col < 0 ? "" : ", " + std::to_string(col)) +
                        "] is not finite: " + std::string(py::str(py::float_(v))));
}

}  // namespace pdr::python
