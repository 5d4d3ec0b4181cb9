// JSON and parameters to Python and back.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

// ---- conversions -------------------------------------------------------------------------

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return l;
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return d;
    }
    default:
      throw std::logic_error("unexpected JSON value");
  }
}

/// A Python value as --set writes it: true/false, or the shortest text giving the same double.
std::string field_text(const std::string& key, const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v)) return std::string(py::str(v));
  if (py::hasattr(v, "__float__")) return std::string(py::repr(py::float_(py::reinterpret_borrow<py::object>(v))));
  throw py::type_error("parameter " + key + " takes a number, a bool or a string, got " +
                       std::string(py::str(py::type::of(v).attr("__name__"))));
}

/// A parameter's value as Python holds it: a str for choices and names, a bool for switches, an
/// int for counts (samples, steps, codes), else a float, in its field unit.
py::object parameter_value(const engine::ParameterInfo& p, double value_si) {
  if (p.type != engine::ParameterType::kNumber) return py::str(p.text);
  const double field = value_si / p.to_si;
  if (p.unit == "bool") return py::bool_(field != 0.0);
  if ((p.unit == "samples" || p.unit == "steps" || p.unit == "code") && field == std::floor(field) &&
      std::abs(field) < 1e15)
    return py::int_(static_cast<long long>(field));
  return py::float_(field);
}

const char* parameter_type(const engine::ParameterInfo& p) {
  if (p.type == engine::ParameterType::kChoice) return "choice";
  if (p.type == engine::ParameterType::kName) return "name";
  if (p.unit == "bool") return "bool";
  return p.unit == "samples" || p.unit == "steps" || p.unit == "code" ? "int" : "float";
}

py::dict parameter_dict(const engine::Algorithm& a) {
  py::dict d;
  for (const auto& p : a.parameters()) d[py::str(p.key)] = parameter_value(p, p.value_si);
  return d;
}

/// "key=value" assignments in field units, as --set takes them, from dicts of Python values.
std::vector<std::string> assignments_of(std::initializer_list<const py::dict*> dicts) {
  std::vector<std::string> out;
  for (const auto* d : dicts) {
    if (!d) continue;
    for (const auto& [k, v] : *d) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error("parameter names are strings such as 'stance.threshold', got " +
                             std::string(py::str(py::type::of(k).attr("__name__"))));
      const auto key = k.cast<std::string>();
      out.push_back(key + "=" + field_text(key, v));
    }
  }
  return out;
}

void warn_all(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 2) != 0) throw py::error_already_set();  // warnings as errors
}

}  // namespace pdr::python
