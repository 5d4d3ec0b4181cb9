// pdrbench._core: the engine, readers, sweep, simulator and statistics for Python (docs/usage/python.md).
// Arrays out of the engine are numpy views of its own memory (no copy); arrays in are whatever
// np.asarray(x, dtype=float64) reads (float64 arrays without a copy), checked for shape and
// finite values, then copied once into the engine's sample layout. Every engine call runs
// without the GIL. Bad input raises ValueError with the command line's message.
#include <Eigen/Geometry>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <type_traits>
#include <variant>
#include <string>
#include <vector>

#include "datasets/input_error.hpp"
#include "datasets/formats/timestamps.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "engine/ins/madgwick.hpp"
#include "engine/registry.hpp"
#include "experiments/algorithm_config.hpp"
#include "experiments/config.hpp"
#include "experiments/sweep_statistics.hpp"
#include "experiments/truth_report.hpp"
#include "experiments/runner.hpp"
#include "experiments/sweep_run.hpp"
#include "experiments/walk.hpp"
#include "reports/atomic_file.hpp"
#include "reports/outputs.hpp"
#include "reports/results_json.hpp"
#include "stats/multiple_comparisons.hpp"
#include "stats/nonparametric.hpp"
#include "stats/shapiro_wilk.hpp"
#include "stats/t_tests.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace pdr::python {
/// An argument taken as any Python object and converted by the function itself (so the error
/// names the argument), shown in signatures as `Tag::name` instead of pybind's "object".
template <class Tag>
struct Any {
  py::object obj;
};
// What each tag shows in help()'s signatures.
#define PDR_SIGNATURE_TAG(tag, text)                           \
  struct tag {                                                 \
    static constexpr auto name = py::detail::const_name(text); \
  }
PDR_SIGNATURE_TAG(ArrayLikeTag, "numpy.typing.ArrayLike");
PDR_SIGNATURE_TAG(PathTag, "str | os.PathLike[str]");
PDR_SIGNATURE_TAG(ImuTag, "int | str");
PDR_SIGNATURE_TAG(OptionalTextTag, "str | None");
PDR_SIGNATURE_TAG(FormatTag, "str | os.PathLike[str] | None");
PDR_SIGNATURE_TAG(OptionalNumberTag, "float | None");
PDR_SIGNATURE_TAG(FlagTag, "bool");
PDR_SIGNATURE_TAG(TextTag, "str");
PDR_SIGNATURE_TAG(RecordingTag, "Recording");
PDR_SIGNATURE_TAG(ParamsTag, "dict[str, str | bool | int | float] | None");
#undef PDR_SIGNATURE_TAG
using ArrayLike = Any<ArrayLikeTag>;
}  // namespace pdr::python

namespace pybind11::detail {
template <class Tag>
struct type_caster<pdr::python::Any<Tag>> {
  PYBIND11_TYPE_CASTER(pdr::python::Any<Tag>, Tag::name);
  bool load(handle src, bool) {
    value.obj = reinterpret_borrow<object>(src);
    return true;
  }
  static handle cast(const pdr::python::Any<Tag>& v, return_value_policy, handle) { return v.obj.inc_ref(); }
};
}  // namespace pybind11::detail

namespace pdr::python {

namespace {

/// A recording with its ground truth (datasets::Recording::truth, exposed as the Python class of
/// its kind) and the format it was read in.
struct Recording {
  datasets::Recording rec;
  /// The file format (its algorithm defaults); for arrays an unnamed one holding the step and
  /// time policy of their t / rate_hz.
  std::optional<datasets::CsvFormat> format;
  std::string truth_from;  ///< where its truth came from (walk's ground_truth.from); empty for arrays
};

struct Result {
  engine::RunResult run;
  std::shared_ptr<const Recording> recording;  ///< what was run: its times and truth
  py::dict metrics;                            ///< walk's JSON record
  py::dict parameters;                         ///< every parameter after configuration, in its field unit
  std::string algorithm;
};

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

/// The shortest decimal text that reads back as the same double (a setting's exact value).
std::string exact_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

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

constexpr const char* kTakesParams = "a dict of parameter names to values in field units ({'stance.threshold': 1e5})";
constexpr const char* kTakesAlgorithm = "a registered algorithm id (a str, see algorithms())";

std::shared_ptr<Recording> recording_from_arrays(std::optional<ArrayLike> t_in, std::optional<ArrayLike> accel_in,
                                                 std::optional<ArrayLike> gyro_in,
                                                 const Any<OptionalNumberTag>& rate_arg,
                                                 const Any<OptionalTextTag>& config_arg,
                                                 const Any<OptionalNumberTag>& true_length_arg,
                                                 const Any<TextTag>& id_arg) {
  const auto rate_hz = optional_number(rate_arg.obj, "rate_hz", "a sample rate in Hz (a number) or None");
  const auto config = optional_text(config_arg.obj, "config", "a range configuration name such as 'C33' (str) or None");
  const auto true_length_m = optional_number(true_length_arg.obj, "true_length_m", "a length in m (a number) or None");
  const auto id = text_argument(id_arg.obj, "id", "a name for the recording (a str)");
  std::optional<py::object> t, accel, gyro;
  if (t_in) t = t_in->obj;
  if (accel_in) accel = accel_in->obj;
  if (gyro_in) gyro = gyro_in->obj;
  if (t && !accel && !gyro) {  // one DataFrame with the SI format's column names
    const py::object frame = *t;
    accel = frame_columns(frame, {"ax", "ay", "az"});
    gyro = frame_columns(frame, {"gx", "gy", "gz"});
    if (!accel || !gyro)
      throw py::type_error(
          "a Recording from one argument takes a DataFrame with columns ax, ay, az [m/s^2], gx, gy, gz "
          "[rad/s] and t [s] (or rate_hz=); got " +
          std::string(py::str(py::type::of(frame).attr("__name__"))));
    t = frame_columns(frame, {"t"});
    if (t) t = (**t)["t"];
  } else {
    if (!accel || !gyro) throw py::type_error("Recording needs accel (N, 3) [m/s^2] and gyro (N, 3) [rad/s]");
    if (auto c = frame_columns(*accel, {"ax", "ay", "az"})) accel = c;  // a DataFrame's columns by name
    if (auto c = frame_columns(*gyro, {"gx", "gy", "gz"})) gyro = c;
  }
  if (rate_hz && !(*rate_hz > 0.0 && std::isfinite(*rate_hz)))
    throw py::value_error("rate_hz must be a positive rate in Hz, got " + std::string(py::repr(py::float_(*rate_hz))));
  if (!t && !rate_hz) throw py::value_error("give t (N,) [s] or rate_hz: without either the time step is unknown");
  if (true_length_m && (!(*true_length_m > 0.0) || !std::isfinite(*true_length_m)))  // None: no length, no EP/ED
    throw py::value_error("true_length_m must be a positive length in m, got " + std::to_string(*true_length_m));
  std::optional<py::array> ta;
  if (t) ta = as_float64(*t, "t", 0, std::nullopt, "");
  const auto fa = as_float64(*accel, "accel", 3, ta ? std::optional(ta->shape(0)) : std::nullopt, "t");
  const auto wa = as_float64(*gyro, "gyro", 3, fa.shape(0), ta ? "t" : "accel");
  auto out = std::make_shared<Recording>();
  auto& rec = out->rec;
  rec.id = rec.source = id;
  rec.true_length_m = true_length_m;
  out->truth_from = true_length_m ? "true_length_m" : "none";
  if (config) {
    rec.config = engine::parse_config_code(*config);
    if (!rec.config) throw py::value_error("unknown configuration '" + *config + "' (C00 .. C33)");
  }
  const auto fv = fa.unchecked<double, 2>();  // strided access: any memory layout is read as given
  const auto wv = wa.unchecked<double, 2>();
  rec.samples.resize(static_cast<std::size_t>(fa.shape(0)));
  for (py::ssize_t k = 0; k < fa.shape(0); ++k) {
    auto& s = rec.samples[static_cast<std::size_t>(k)];
    s.t_s = ta ? ta->unchecked<double, 1>()(k) : static_cast<double>(k) / *rate_hz;
    if (!std::isfinite(s.t_s)) not_finite("t", k, -1, s.t_s);
    if (k > 0 && !(s.t_s > rec.samples[static_cast<std::size_t>(k) - 1].t_s))
      throw py::value_error("t must increase: t[" + std::to_string(k) + "] = " +
                            std::string(py::repr(py::float_(s.t_s))) + " after t[" + std::to_string(k - 1) + "] = " +
                            std::string(py::repr(py::float_(rec.samples[static_cast<std::size_t>(k) - 1].t_s))));
    for (int i = 0; i < 3; ++i) {
      s.b_f[i] = fv(k, i);
      s.b_omega[i] = wv(k, i);
      if (!std::isfinite(s.b_f[i])) not_finite("accel", k, i, s.b_f[i]);
      if (!std::isfinite(s.b_omega[i])) not_finite("gyro", k, i, s.b_omega[i]);
    }
  }
  // The step the algorithms take, as a format states it for its files (walk.hpp): rate_hz's, or
  // the median step of t; with t the engine integrates over the recorded steps.
  const double step_s = rate_hz ? 1.0 / *rate_hz : datasets::check_timestamps(rec.samples, 0.0).nominal_step_s;
  if (!(step_s > 0.0)) throw py::value_error("one sample has no time step: give rate_hz");
  datasets::CsvFormat f;
  f.nominal_rate_hz = 1.0 / step_s;
  f.algorithm_settings = {{"dt", exact_text(step_s)}};
  if (ta) f.algorithm_settings.emplace_back("time.use_timestamps", "true");
  out->rec.facts = datasets::recording_facts(f);
  out->format = std::move(f);
  return out;
}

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

// ---- the API -----------------------------------------------------------------------------

py::list algorithms() {
  py::list out;
  for (auto make : engine::algorithm_factories()) {
    const auto a = make();
    py::dict params;
    for (const auto& p : a->parameters()) {
      py::dict info("unit"_a = p.unit, "type"_a = parameter_type(p), "default"_a = parameter_value(p, p.value_si),
                    "doc"_a = p.doc);
      if (p.type == engine::ParameterType::kChoice) info["choices"] = p.choices;
      params[py::str(p.key)] = info;
    }
    out.append(py::dict("id"_a = a->id(), "description"_a = a->description(), "parameters"_a = params));
  }
  return out;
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

std::shared_ptr<Recording> load(const Any<PathTag>& path, const Any<FormatTag>& format_arg, const Any<ImuTag>& imu,
                                const Any<OptionalTextTag>& config_arg, const Any<OptionalNumberTag>& true_length_arg,
                                const Any<FlagTag>& strict_time_arg) {
  const auto format = optional_name_or_path(format_arg.obj, "format",
                                            "a format name or a path to a format file (str or os.PathLike) or None");
  const auto config = optional_text(config_arg.obj, "config", "a range configuration name such as 'C33' (str) or None");
  const auto true_length_m = optional_number(true_length_arg.obj, "true_length_m", "a length in m (a number) or None");
  const bool strict_time = flag_argument(strict_time_arg.obj, "strict_time");
  experiments::WalkInput in{path_argument(path.obj, "path"),
                            1,
                            format.value_or("auto"),
                            config.value_or(""),
                            true_length_m,
                            strict_time,
                            "",
                            {}};
  imu_argument(imu.obj, in);
  auto out = std::make_shared<Recording>();
  {
    py::gil_scoped_release free;
    auto loaded = experiments::load_walk(in, &out->truth_from);
    out->rec = std::move(loaded.recording);
    out->format = std::move(loaded.format);
  }
  return out;  // with the truth, labels and scalars the file's reader found (CSV: a format file's label columns)
}

Result run(const Any<TextTag>& algorithm_arg, const Any<RecordingTag>& recording_arg,
           const std::optional<Any<PathTag>>& params_file, const Any<ParamsTag>& params_arg, const py::kwargs& kwargs) {
  const auto algorithm = text_argument(algorithm_arg.obj, "algorithm", kTakesAlgorithm);
  if (!py::isinstance<Recording>(recording_arg.obj))
    wrong_type("recording", "a Recording (from load(), simulate() or Recording(t, accel, gyro))", recording_arg.obj);
  const auto recording = recording_arg.obj.cast<std::shared_ptr<Recording>>();
  const auto params = optional_dict(params_arg.obj, "params", kTakesParams);
  const auto assignments = assignments_of({params ? &*params : nullptr, &kwargs});
  const std::string file = params_file ? path_argument(params_file->obj, "params_file") : "";
  Result r;
  r.algorithm = algorithm;
  r.recording = recording;
  experiments::WalkOutcome walk;
  std::unique_ptr<engine::Algorithm> a;
  {
    py::gil_scoped_release free;
    a = experiments::make_algorithm_or_throw(algorithm);
    const auto* format = recording->format ? &*recording->format : nullptr;
    const auto notes = experiments::configure_walk_algorithm(*a, format, file, assignments, &recording->rec);
    walk = experiments::run_walk(*a, recording->rec, recording->rec.source, format ? format->name : "",
                                 recording->truth_from, notes);
  }
  warn_all(walk.warnings);
  if (!walk.failure.empty()) throw py::value_error(walk.failure);
  r.run = std::move(walk.result);
  r.metrics = to_python(walk.record);
  r.parameters = parameter_dict(*a);
  return r;
}

/// The parameters `algorithm` runs with after `params` (field units), before any recording's
/// format: raises what run would for an unknown key or a bad value.
py::dict configured_parameters(const Any<TextTag>& algorithm_arg, const Any<ParamsTag>& params_arg) {
  const auto algorithm = text_argument(algorithm_arg.obj, "algorithm", kTakesAlgorithm);
  const auto params = optional_dict(params_arg.obj, "params", kTakesParams);
  const auto assignments = assignments_of({params ? &*params : nullptr});
  auto a = experiments::make_algorithm_or_throw(algorithm);
  experiments::configure_walk_algorithm(*a, nullptr, "", assignments);
  return parameter_dict(*a);
}

/// The estimate in the frame of the recording's trajectory truth (experiments/truth_report.hpp);
/// `yaw_rad` receives the rotation applied (nullopt through a mirror).
std::vector<engine::Vec3> aligned_positions(const Result& r, const std::string& method,
                                            std::optional<double>* yaw_rad = nullptr) {
  experiments::TruthAlignment how{};
  if (method == "ate")
    how = experiments::TruthAlignment::kAte;
  else if (method == "pyshoe")
    how = experiments::TruthAlignment::kPyshoe;
  else
    throw py::value_error(
        "method must be 'ate' (the ATE's yaw and offset) or 'pyshoe' (PyShoe's ARMSE alignment), got '" + method + "'");
  py::gil_scoped_release free;
  return experiments::estimate_in_truth_frame(r.recording->rec, r.run, how, yaw_rad);
}

/// A DataFrame indexed by the recording's time [s]: positions (and velocities when the run has
/// them) as columns named with their axis and unit, the attitude turned by `turn_yaw_rad` about
/// z (none: no attitude columns) as a unit quaternion q_w, q_x, q_y, q_z (w >= 0) and its ZYX
/// yaw, and the stance flags.
py::object data_frame(const Result& r, const std::vector<engine::Vec3>& pos, bool with_velocity,
                      std::optional<double> turn_yaw_rad) {
  py::module_ pandas;
  try {
    pandas = py::module_::import("pandas");
  } catch (py::error_already_set&) {
    throw py::import_error("Result.frame() and Result.aligned() need pandas (Debian: python3-pandas)");
  }
  const auto& samples = r.recording->rec.samples;
  const auto column = [](const std::vector<engine::Vec3>& v, Eigen::Index i) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    auto m = a.mutable_unchecked<1>();
    for (std::size_t k = 0; k < v.size(); ++k) m(static_cast<py::ssize_t>(k)) = v[k][i];
    return a;
  };
  py::array_t<double> t(static_cast<py::ssize_t>(samples.size()));
  for (std::size_t k = 0; k < samples.size(); ++k) t.mutable_at(static_cast<py::ssize_t>(k)) = samples[k].t_s;
  py::dict cols;
  const char* axis[] = {"x", "y", "z"};
  for (Eigen::Index i = 0; i < 3; ++i) cols[py::str(std::string("pos_") + axis[i] + "_m")] = column(pos, i);
  if (with_velocity && r.run.diag.n_vel.size() == pos.size())
    for (Eigen::Index i = 0; i < 3; ++i)
      cols[py::str(std::string("vel_") + axis[i] + "_mps")] = column(r.run.diag.n_vel, i);
  const auto& C_nb = r.run.diag.C_nb;
  if (turn_yaw_rad && C_nb.size() == pos.size()) {
    const engine::Mat3 R = Eigen::AngleAxisd(*turn_yaw_rad, engine::Vec3::UnitZ()).toRotationMatrix();
    py::array_t<double> q(std::vector<py::ssize_t>{static_cast<py::ssize_t>(pos.size()), 4});
    py::array_t<double> yaw(static_cast<py::ssize_t>(pos.size()));
    auto qm = q.mutable_unchecked<2>();
    auto ym = yaw.mutable_unchecked<1>();
    for (std::size_t k = 0; k < pos.size(); ++k) {
      const engine::Mat3 C = *turn_yaw_rad == 0.0 ? C_nb[k] : engine::Mat3(R * C_nb[k]);
      const engine::Vec4 e = engine::C_nb_to_quat(C);  // w >= 0, as walk --trajectory writes it
      const auto row = static_cast<py::ssize_t>(k);
      for (py::ssize_t i = 0; i < 4; ++i) qm(row, i) = e(i);
      ym(row) = std::atan2(C(1, 0), C(0, 0));  // ZYX yaw: the heading of body x
    }
    const char* names[] = {"q_w", "q_x", "q_y", "q_z"};
    for (py::ssize_t i = 0; i < 4; ++i)
      cols[names[i]] = q[py::make_tuple(py::slice(py::none(), py::none(), py::none()), i)];
    cols["yaw_rad"] = yaw;
  }
  py::array_t<bool> stance(static_cast<py::ssize_t>(pos.size()));
  for (std::size_t k = 0; k < pos.size(); ++k)
    stance.mutable_at(static_cast<py::ssize_t>(k)) = k < r.run.diag.stance.size() && r.run.diag.stance[k] != 0;
  cols["stance"] = stance;
  return pandas.attr("DataFrame")(cols, "index"_a = pandas.attr("Index")(t, "name"_a = "t_s"));
}

py::object sweep(const std::filesystem::path& config_path, const std::optional<std::filesystem::path>& out,
                 std::size_t threads) {
  std::string json;
  {
    py::gil_scoped_release free;
    const auto config = experiments::load_sweep_config(config_path.string());
    if (out) reports::ensure_writable_dir(out->string());  // before any work, as `pdrbench run`
    experiments::RunOptions ro;
    ro.threads = threads;
    ro.command_line = "pdrbench.sweep(" + config_path.string() + ")";
    // The same path as `pdrbench run` (sweep_run.hpp); Python keeps its own Ctrl-C (KeyboardInterrupt).
    const auto results = experiments::run_and_write(config, ro, {out ? out->string() : "", false});
    json = reports::results_to_json(results);
  }
  return py::module_::import("json").attr("loads")(json);
}

py::list simulate(const std::string& config, int walks, std::uint64_t seed, int imu, const std::string& regime,
                  double length_m) {
  datasets::sim::SimulationRequest req;
  const auto code = engine::parse_config_code(config);
  if (!code) throw py::value_error("unknown configuration '" + config + "' (C00 .. C33)");
  if (walks < 1 || walks > 99) throw py::value_error("walks must be 1 .. 99, got " + std::to_string(walks));
  if (imu != 1 && imu != 2) throw py::value_error("imu must be 1 or 2, got " + std::to_string(imu));
  req.config = *code;
  req.seed = seed;
  req.regime = datasets::sim::parse_regime(regime);
  req.length_m = length_m;
  py::list out;
  for (int i = 1; i <= walks; ++i) {
    auto r = std::make_shared<Recording>();
    {
      py::gil_scoped_release free;
      // Walk i alone, as the sweep materialises it (experiments/runner.cpp), so numbers match `pdrbench run`.
      auto walk = datasets::sim::simulate_walk(req, i);
      auto& rec = r->rec = datasets::sim::to_recording(walk, imu, req.config);
      const auto& truth = walk.truth;
      // The true path at the samples, on the IMU's clock (the simulator counts from the first sample).
      datasets::TrajectoryTruth path;
      path.pos_m = truth.n_pos;
      path.per_imu_sample = true;
      path.frame = "simulated course, z up";
      for (const auto& sample : rec.samples) path.t_s.push_back(sample.t_s);
      rec.truth = std::move(path);
      rec.scalars = {{"path_length_m", truth.path_length_m},
                     {"speed_mps", truth.speed_mps},
                     {"walking_time_s", truth.walking_time_s},
                     {"strides", truth.strides}};
    }
    out.append(py::cast(r));
  }
  return out;
}

// ---- statistics --------------------------------------------------------------------------

py::dict welch_dict(const stats::WelchResult& r) {
  return py::dict("n_a"_a = r.n_a, "n_b"_a = r.n_b, "mean_a"_a = r.mean_a, "mean_b"_a = r.mean_b, "t"_a = r.t,
                  "df"_a = r.df, "p"_a = r.p, "p_less"_a = r.p_less, "p_greater"_a = r.p_greater, "ci_low"_a = r.ci_low,
                  "ci_high"_a = r.ci_high, "conf_level"_a = r.conf_level);
}

void bind_stats(py::module_& m) {
  m.def(
      "shapiro",
      [](const std::vector<double>& x) {
        const auto r = stats::shapiro_wilk(x);
        return py::dict("n"_a = r.n, "W"_a = r.W, "p"_a = r.p);
      },
      "x"_a, "Shapiro-Wilk normality test (Royston's AS R94, as R's shapiro.test); 3 to 5000 values.");
  m.def(
      "welch",
      [](const std::vector<double>& a, const std::vector<double>& b, double conf_level) {
        return welch_dict(stats::welch_t_test(a, b, conf_level));
      },
      "a"_a, "b"_a, "conf_level"_a = 0.95,
      "Welch two-sample t-test (R's t.test(a, b)); the interval is of mean_a - mean_b.");
  m.def(
      "paired",
      [](const std::vector<double>& a, const std::vector<double>& b, double conf_level) {
        if (a.size() != b.size())
          throw py::value_error("paired t-test needs as many values in a (" + std::to_string(a.size()) + ") as in b (" +
                                std::to_string(b.size()) + ")");
        const auto r = stats::paired_t_test(a, b, conf_level);
        return py::dict("n"_a = r.n, "mean_diff"_a = r.mean_diff, "t"_a = r.t, "df"_a = r.df, "p"_a = r.p,
                        "ci_low"_a = r.ci_low, "ci_high"_a = r.ci_high, "conf_level"_a = r.conf_level);
      },
      "a"_a, "b"_a, "conf_level"_a = 0.95, "Paired t-test of a - b (R's t.test(a, b, paired = TRUE)).");
  m.def(
      "mannwhitney",
      [](const std::vector<double>& a, const std::vector<double>& b) {
        const auto r = stats::mann_whitney_u(a, b);
        return py::dict("n_a"_a = r.n_a, "n_b"_a = r.n_b, "U"_a = r.U, "p"_a = r.p);
      },
      "a"_a, "b"_a,
      "Mann-Whitney U, normal approximation with tie and continuity correction (R's wilcox.test(exact = FALSE)).");
  m.def(
      "holm", [](const std::vector<double>& p) { return stats::holm_adjust(p); }, "p"_a,
      "Holm's step-down adjusted p-values in input order (R's p.adjust(p, 'holm')).");
}

/// An __init__ for a class Python does not construct (help() then shows who makes it, not
/// pybind's generic `*args, **kwargs`): calling it is a TypeError saying so.
template <class C>
void made_elsewhere(py::class_<C>& c, const char* maker) {
  c.def(py::init([]() -> C { throw py::type_error("not constructed directly: see help() for what makes it"); }), maker);
}

/// The kinds of datasets::GroundTruth, arrays as views of the recording's memory.
void bind_truth(py::module_& m) {
  using datasets::TrajectoryTruth, datasets::FootstepTruth;
  py::class_<TrajectoryTruth> trajectory_class(m, "TrajectoryTruth",
                                               "True positions with their own timestamps (motion capture, simulation)");
  made_elsewhere(trajectory_class, "Made by load() and simulate(): a Recording's truth.");
  trajectory_class.def_property_readonly("kind", [](const TrajectoryTruth&) { return "trajectory"; })
      .def_property_readonly(
          "t",
          [](py::object self) {
            const auto& t = self.cast<const TrajectoryTruth&>().t_s;
            return view(t.empty() ? nullptr : t.data(), t.size(), 0, sizeof(double), self);
          },
          "time of each position (K,) [s], on the IMU's clock")
      .def_property_readonly(
          "position", [](py::object self) { return vec3_view(self.cast<const TrajectoryTruth&>().pos_m, self); },
          "true positions K x 3 [m] in `frame`")
      .def_readonly("per_imu_sample", &TrajectoryTruth::per_imu_sample, "position k belongs to IMU sample k")
      .def_readonly("z_up", &TrajectoryTruth::z_up)
      .def_readonly("left_handed", &TrajectoryTruth::left_handed,
                    "mirror image of a right-handed frame (PyShoe's VICON); Result.aligned applies it")
      .def_readonly("frame", &TrajectoryTruth::frame)
      .def("__repr__", [](const TrajectoryTruth& t) {
        return "<pdrbench.TrajectoryTruth " + std::to_string(t.pos_m.size()) + " positions" +
               (t.per_imu_sample ? " (per IMU sample)" : "") + ", " + t.frame + ">";
      });
  py::class_<FootstepTruth> footsteps_class(m, "FootstepTruth",
                                            "Measured floor positions of the foot's footfalls, per stride number");
  made_elsewhere(footsteps_class, "Made by load(): a Recording's truth.");
  footsteps_class.def_property_readonly("kind", [](const FootstepTruth&) { return "footsteps"; })
      .def_readonly("stride", &FootstepTruth::stride)
      .def_property_readonly(
          "position", [](py::object self) { return vec3_view(self.cast<const FootstepTruth&>().pos_m, self); },
          "footfall positions K x 3 [m] in `frame`")
      .def_readonly("frame", &FootstepTruth::frame)
      .def("__repr__", [](const FootstepTruth& t) {
        return "<pdrbench.FootstepTruth " + std::to_string(t.pos_m.size()) + " footfalls, " + t.frame + ">";
      });
  py::class_<datasets::ClosedLoopTruth> closed_class(m, "ClosedLoopTruth", "The foot ends where it started");
  made_elsewhere(closed_class, "Made by load(): a Recording's truth.");
  closed_class.def_property_readonly("kind", [](const datasets::ClosedLoopTruth&) { return "closed_loop"; })
      .def("__repr__",
           [](const datasets::ClosedLoopTruth&) { return "<pdrbench.ClosedLoopTruth: ends where it started>"; });
  py::class_<datasets::LengthTruth> length_class(m, "LengthTruth", "Only the walk's length is known");
  made_elsewhere(length_class, "Made by load(): a Recording's truth.");
  length_class.def_property_readonly("kind", [](const datasets::LengthTruth&) { return "length"; })
      .def_readonly("length_m", &datasets::LengthTruth::length_m, "[m]")
      .def_readonly("closed_loop", &datasets::LengthTruth::closed_loop)
      .def("__repr__", [](const datasets::LengthTruth& t) {
        return "<pdrbench.LengthTruth " + std::string(py::str(py::float_(t.length_m))) + " m" +
               (t.closed_loop ? ", closed loop" : "") + ">";
      });
}

}  // namespace
}  // namespace pdr::python

PYBIND11_MODULE(_core, m) {
  using namespace pdr::python;
  using pdr::datasets::InputError;
  namespace engine = pdr::engine;
  m.doc() = "pdrbench: foot-mounted inertial PDR engine, readers, sweeps and statistics";
  m.attr("__version__") = PDR_VERSION;
  // What exits 2 on the command line: bad files and configs (InputError) and bad arguments
  // (std::invalid_argument, which pybind11 already maps to ValueError).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  bind_truth(m);

  py::class_<Recording, std::shared_ptr<Recording>>(m, "Recording", "One IMU's recording of one walk, SI units")
      .def(py::init(&recording_from_arrays), "t"_a = py::none(), "accel"_a = py::none(), "gyro"_a = py::none(),
           py::kw_only(), "rate_hz"_a = py::none(), "config"_a = py::none(), "true_length_m"_a = py::none(),
           "id"_a = "arrays",
           "A recording from arrays: t (N,) [s], accel (N, 3) [m/s^2], gyro (N, 3) [rad/s], body frame, as\n"
           "anything np.asarray(x, dtype=float64) reads (lists, float32, int64 t, DataFrames: accel by\n"
           "columns ax, ay, az and gyro by gx, gy, gz when it has them); or one DataFrame with columns\n"
           "t, ax, ay, az, gx, gy, gz. t must increase; the algorithms integrate over its steps (nominal\n"
           "step: its median step, or 1 / rate_hz when given). Without t, rate_hz [Hz] gives a fixed step.")
      .def_property_readonly(
          "t",
          [](py::object self) {
            const auto& s = self.cast<const Recording&>().rec.samples;
            return view(s.empty() ? nullptr : &s[0].t_s, s.size(), 0, sizeof(engine::ImuSample), self);
          },
          "timestamps (N,) [s]")
      .def_property_readonly(
          "accel",
          [](py::object self) {
            const auto& s = self.cast<const Recording&>().rec.samples;
            return view(s.empty() ? nullptr : s[0].b_f.data(), s.size(), 3, sizeof(engine::ImuSample), self);
          },
          "specific force N x 3 [m/s^2], body frame")
      .def_property_readonly(
          "gyro",
          [](py::object self) {
            const auto& s = self.cast<const Recording&>().rec.samples;
            return view(s.empty() ? nullptr : s[0].b_omega.data(), s.size(), 3, sizeof(engine::ImuSample), self);
          },
          "angular rate N x 3 [rad/s], body frame")
      .def_property_readonly("id", [](const Recording& r) { return r.rec.id; })
      .def_property_readonly("source", [](const Recording& r) { return r.rec.source; })
      .def_property_readonly("imu", [](const Recording& r) { return r.rec.imu; })
      .def_property_readonly(
          "config",
          [](const Recording& r) -> std::optional<std::string> {
            return r.rec.config ? std::optional(engine::config_code(*r.rec.config)) : std::nullopt;
          },
          "MPU-6050 range configuration C<accel><gyro>, or None")
      .def_property_readonly(
          "format",
          [](const Recording& r) -> std::optional<std::string> {
            return r.format && !r.format->name.empty() ? std::optional(r.format->name) : std::nullopt;
          },
          "the file format it was read in (its algorithm defaults apply in run), or None for arrays")
      .def_property_readonly(
          "rate_hz",
          [](const Recording& r) -> std::optional<double> {
            return r.format && r.format->nominal_rate_hz > 0.0 ? std::optional(r.format->nominal_rate_hz)
                                                               : std::nullopt;
          },
          "nominal sample rate [Hz] of the format or the arrays (None when the format states none)")
      .def_property(
          "true_length_m", [](const Recording& r) { return r.rec.true_length_m; },
          [](Recording& r, double v) {
            if (!(v > 0.0) || !std::isfinite(v)) throw py::value_error("true_length_m must be a positive length in m");
            r.rec.true_length_m = v;
          },
          "true length D_T of the walk [m], the denominator of EP and ED")
      .def_property_readonly(
          "clipped",
          [](const Recording& r) {
            return py::dict("accel"_a = r.rec.clipped.accel_samples, "gyro"_a = r.rec.clipped.gyro_samples);
          },
          "samples with a saturated accelerometer / gyroscope axis")
      .def_property_readonly(
          "truth",
          [](py::object self) -> py::object {
            return std::visit(
                [&](const auto& g) -> py::object {
                  if constexpr (std::is_same_v<std::decay_t<decltype(g)>, std::monostate>)
                    return py::none();
                  else
                    return py::cast(&g, py::return_value_policy::reference_internal, self);
                },
                self.cast<const Recording&>().rec.truth);
          },
          "what the dataset knows of the true motion (TrajectoryTruth, FootstepTruth, ClosedLoopTruth, "
          "LengthTruth), or None")
      .def_property_readonly(
          "labels",
          [](py::object self) {
            py::dict d;
            for (const auto& [name, v] : self.cast<const Recording&>().rec.labels)
              d[py::str(name)] = flags_view(v, self);
            return d;
          },
          "per-sample stance labels stored with the recording, by name (True = at rest)")
      .def_property_readonly(
          "scalars", [](const Recording& r) { return r.rec.scalars; },
          "named numbers stored with the recording (a simulated walk: its true speed, strides, ...)")
      .def("__len__", [](const Recording& r) { return r.rec.samples.size(); })
      .def("__repr__", [](const Recording& r) {
        std::string format = r.format && !r.format->name.empty() ? ", format " + r.format->name : "";
        if (r.format && r.format->nominal_rate_hz > 0.0)
          format += ", " + std::string(py::str(py::float_(r.format->nominal_rate_hz))) + " Hz";
        return "<pdrbench.Recording " + r.rec.id + ": " + std::to_string(r.rec.samples.size()) + " samples" + format +
               ">";
      });

  py::class_<Result> result_class(m, "Result",
                                  "One algorithm's reconstruction of one recording (made by run or Algorithm.run)");
  made_elsewhere(result_class, "Made by run() and Algorithm.run().");
  result_class
      .def_property_readonly(
          "t",
          [](py::object self) {
            const auto& s = self.cast<const Result&>().recording->rec.samples;
            return view(s.empty() ? nullptr : &s[0].t_s, s.size(), 0, sizeof(engine::ImuSample), self);
          },
          "time of each sample (N,) [s], the recording's")
      .def_property_readonly(
          "velocity", [](py::object self) { return vec3_view(self.cast<const Result&>().run.diag.n_vel, self); },
          "velocity N x 3 [m/s], navigation frame; 0 rows for algorithms that do not report it")
      .def_property_readonly(
          "recording", [](const Result& r) { return std::const_pointer_cast<Recording>(r.recording); },
          "the recording that was run")
      .def(
          "frame", [](const Result& r) { return data_frame(r, r.run.n_pos, true, 0.0); },
          "A pandas DataFrame indexed by time t_s [s]: pos_x_m, pos_y_m, pos_z_m (navigation frame),\n"
          "vel_x_mps, vel_y_mps, vel_z_mps (when the algorithm reports velocity), the attitude as the unit\n"
          "quaternion q_w, q_x, q_y, q_z (body to navigation frame, scalar first, q_w >= 0; the rotation of\n"
          "C_nb) and yaw_rad (its ZYX yaw, atan2(C_nb[1, 0], C_nb[0, 0]), in (-pi, pi]), and stance\n"
          "(True = at rest).")
      .def(
          "aligned",
          [](const Result& r, const std::string& method) {
            std::optional<double> yaw;
            auto pos = aligned_positions(r, method, &yaw);
            return data_frame(r, pos, false, yaw);
          },
          "method"_a = "ate",
          "The estimate in its recording's trajectory-truth frame, as a DataFrame like frame() (positions,\n"
          "attitude, stance; no velocity), by exactly the alignment the metrics use: method='ate' the\n"
          "least-squares yaw and offset of ate_2d_m (truth interpolated to the samples), 'pyshoe' PyShoe's\n"
          "start and heading alignment of armse_2d_m; a mirrored (left-handed) truth frame is applied.\n"
          "Plots on truth.position with no further step. The attitude columns (q_w .. q_z, yaw_rad) are\n"
          "turned by the same yaw, body to truth frame; for a mirrored truth (PyShoe's VICON) they are\n"
          "left out: through a mirror no rotation takes the body to the truth's frame. ValueError without\n"
          "a trajectory truth.")
      .def(
          "aligned_position",
          [](py::object self, const std::string& method) {
            auto p = std::make_shared<std::vector<engine::Vec3>>(aligned_positions(self.cast<const Result&>(), method));
            py::capsule owner(new std::shared_ptr<std::vector<engine::Vec3>>(p),
                              [](void* q) { delete static_cast<std::shared_ptr<std::vector<engine::Vec3>>*>(q); });
            return vec3_view(*p, owner);
          },
          "method"_a = "ate", "aligned()'s positions as an N x 3 array [m] in the truth's frame")
      .def_property_readonly(
          "position", [](py::object self) { return vec3_view(self.cast<const Result&>().run.n_pos, self); },
          "position N x 3 [m], navigation frame (z up), starting at 0")
      .def_property_readonly(
          "stance", [](py::object self) { return flags_view(self.cast<const Result&>().run.diag.stance, self); },
          "stance detector output per sample (True = foot at rest)")
      .def_property_readonly(
          "b_gyro", [](py::object self) { return vec3_view(self.cast<const Result&>().run.diag.b_gyro, self); },
          "gyro-bias estimate N x 3 [rad/s]; 0 rows for algorithms without bias states")
      .def_property_readonly(
          "b_accel", [](py::object self) { return vec3_view(self.cast<const Result&>().run.diag.b_accel, self); },
          "accelerometer-bias estimate N x 3 [m/s^2]; 0 rows for algorithms without bias states")
      .def_property_readonly(
          "P_trace",
          [](py::object self) {
            const auto& p = self.cast<const Result&>().run.diag.P_trace;
            return view(p.empty() ? nullptr : p.data(), p.size(), 0, sizeof(double), self);
          },
          "trace of the error covariance per sample")
      .def_property_readonly(
          "C_nb", [](py::object self) { return mat3_view(self.cast<const Result&>().run.diag.C_nb, self); },
          "attitude per sample N x 3 x 3, body to navigation frame (n_v = C_nb[k] @ b_v); a smoother's\n"
          "is the smoothed one; C_nb[-1] equals C_nb_final")
      .def_property_readonly(
          "C_nb_final",
          [](const Result& r) {
            py::array_t<double> a({3, 3});
            auto v = a.mutable_unchecked<2>();
            for (py::ssize_t i = 0; i < 3; ++i)
              for (py::ssize_t j = 0; j < 3; ++j) v(i, j) = r.run.C_nb_final(i, j);
            return a;
          },
          "final attitude, body to navigation frame")
      .def_readonly("metrics", &Result::metrics, "the record `pdrbench walk` prints (EP, ED, distance_m, ...)")
      .def_readonly("parameters", &Result::parameters,
                    "every parameter as run, in its field unit: str for choices and names, bool, int for counts, float")
      .def_readonly("algorithm", &Result::algorithm)
      .def("__repr__", [](const Result& r) {
        return "<pdrbench.Result " + r.algorithm + ": " + std::to_string(r.run.n_pos.size()) + " samples>";
      });

  m.def("algorithms", &algorithms,
        "Registered algorithms: id, description, parameters (unit, type, default in its own type, doc; choices).");
  m.def("load", &load, "path"_a, "format"_a = py::none(), "imu"_a = 1, py::kw_only(), "config"_a = py::none(),
        "true_length_m"_a = py::none(), "strict_time"_a = false,
        "Reads a recording as `pdrbench walk FILE --format --imu --config --true-length --strict-time` does.\n"
        "format None: the one whose columns fit the header (a ValueError names none or several);\n"
        "imu 1 or 2, or 'left' / 'right' where the format knows its feet (gaitmap, fgo).");
  m.def("run", &run, "algorithm"_a, "recording"_a, py::kw_only(), "params_file"_a = py::none(), "params"_a = py::none(),
        "Runs a registered algorithm. Parameters in field units as --set takes them: "
        "run('15IEZ+ZARU+MAD', rec, **{'madgwick.beta': 0.05}) or params={...}.");
  m.def("_configured_parameters", &configured_parameters, "algorithm"_a, "params"_a = py::none(),
        "Every parameter of `algorithm` after `params`, typed; ValueError for an unknown key or a bad value.");
  m.def("sweep", &sweep, "config_path"_a, "out"_a = py::none(), "threads"_a = 0,
        "Runs a sweep config as `pdrbench run` does; returns results.json as a dict (writes the outputs to `out` if "
        "given).");
  m.def("simulate", &simulate, "config"_a = "C33", "walks"_a = 1, "seed"_a = 1, py::kw_only(), "imu"_a = 1,
        "regime"_a = "seed", "length_m"_a = 22.1,
        "Simulated walks 1 .. walks of a seed, with their truth, as the sweep's simulated datasets make them.");
  auto s = m.def_submodule("stats", "Statistical tests on sequences of numbers (R's semantics)");
  bind_stats(s);
}
