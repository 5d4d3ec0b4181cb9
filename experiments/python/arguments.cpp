// Arguments of another type: a TypeError naming the argument, what it takes and what came.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

// ---- arguments of another type: a TypeError naming the argument, what it takes and what came --

std::string type_name(const py::handle& v) { return py::str(py::type::of(v).attr("__name__")); }

[[noreturn]] void wrong_type(const char* name, const char* takes, const py::handle& got) {
  throw py::type_error(std::string(name) + " takes " + takes + ", got " + type_name(got));
}

std::string text_argument(const py::object& v, const char* name, const char* takes) {
  if (!py::isinstance<py::str>(v)) wrong_type(name, takes, v);
  return v.cast<std::string>();
}

std::optional<std::string> optional_text(const py::object& v, const char* name, const char* takes) {
  if (v.is_none()) return std::nullopt;
  return text_argument(v, name, takes);
}

/// None, a str or an os.PathLike (as text).
std::optional<std::string> optional_name_or_path(const py::object& v, const char* name, const char* takes) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (!py::hasattr(v, "__fspath__")) wrong_type(name, takes, v);
  return py::str(py::module_::import("os").attr("fspath")(v)).cast<std::string>();
}

/// None or a real number (int, float, numpy's); a bool is refused, as a length or a rate is none.
std::optional<double> optional_number(const py::object& v, const char* name, const char* takes) {
  if (v.is_none()) return std::nullopt;
  const bool is_bool = py::isinstance<py::bool_>(v) || type_name(v) == "bool_";
  if (is_bool || py::isinstance<py::str>(v) || !py::hasattr(v, "__float__")) wrong_type(name, takes, v);
  return py::float_(v).cast<double>();
}

/// True or False (numpy's bool too).
bool flag_argument(const py::object& v, const char* name) {
  if (!py::isinstance<py::bool_>(v) && type_name(v) != "bool_") wrong_type(name, "True or False (a bool)", v);
  return v.cast<bool>();
}

/// None or a dict (of parameter names to values, checked by assignments_of).
std::optional<py::dict> optional_dict(const py::object& v, const char* name, const char* takes) {
  if (v.is_none()) return std::nullopt;
  if (!py::isinstance<py::dict>(v)) wrong_type(name, takes, v);
  return v.cast<py::dict>();
}

/// 1 or 2, or "left" / "right" for formats that know their feet; TypeError for anything else.
void imu_argument(const py::object& imu, experiments::WalkInput& in) {
  if (py::isinstance<py::str>(imu)) {
    in.foot = imu.cast<std::string>();
    if (in.foot != "left" && in.foot != "right")
      throw py::value_error("imu must be 1, 2, 'left' or 'right', got '" + in.foot + "'");
    return;
  }
  if (!py::isinstance<py::int_>(imu) || py::isinstance<py::bool_>(imu))
    throw py::type_error("imu must be 1, 2, 'left' or 'right', got " +
                         std::string(py::str(py::type::of(imu).attr("__name__"))));
  in.imu = imu.cast<int>();
}

/// os.fspath(path) as text; TypeError naming the argument.
std::string path_argument(const py::object& path, const char* name) {
  try {
    return py::str(py::module_::import("os").attr("fspath")(path)).cast<std::string>();
  } catch (py::error_already_set&) {
    throw py::type_error(std::string(name) + " must be a str or os.PathLike, got " +
                         std::string(py::str(py::type::of(path).attr("__name__"))));
  }
}

}  // namespace pdr::python
