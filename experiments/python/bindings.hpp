#pragma once
// What the files of the pdrbench._core module share (one file per bound type: recording.cpp,
// result.cpp, truth.cpp, stats.cpp; module.cpp binds the functions).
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

inline constexpr const char* kTakesParams =
    "a dict of parameter names to values in field units ({'stance.threshold': 1e5})";
inline constexpr const char* kTakesAlgorithm = "a registered algorithm id (a str, see algorithms())";

/// An __init__ for a class Python does not construct (help() then shows who makes it, not
/// pybind's generic `*args, **kwargs`): calling it is a TypeError saying so.
template <class C>
void made_elsewhere(py::class_<C>& c, const char* maker) {
  c.def(py::init([]() -> C { throw py::type_error("not constructed directly: see help() for what makes it"); }), maker);
}

py::array view(const double* first, std::size_t count, std::size_t cols, std::size_t row_bytes, py::handle owner);
py::array vec3_view(const std::vector<engine::Vec3>& v, py::handle owner);
py::array mat3_view(const std::vector<engine::Mat3>& v, py::handle owner);
py::array flags_view(const std::vector<std::uint8_t>& v, py::handle owner);
py::array as_float64(const py::object& obj, const char* name, std::size_t cols, std::optional<py::ssize_t> n,
                     const char* ref);
std::optional<py::object> frame_columns(const py::object& frame, std::initializer_list<const char*> names);
[[noreturn]] void not_finite(const char* name, py::ssize_t row, int col, double v);
std::string type_name(const py::handle& v);
[[noreturn]] void wrong_type(const char* name, const char* takes, const py::handle& got);
std::string text_argument(const py::object& v, const char* name, const char* takes);
std::optional<std::string> optional_text(const py::object& v, const char* name, const char* takes);
std::optional<std::string> optional_name_or_path(const py::object& v, const char* name, const char* takes);
std::optional<double> optional_number(const py::object& v, const char* name, const char* takes);
bool flag_argument(const py::object& v, const char* name);
std::optional<py::dict> optional_dict(const py::object& v, const char* name, const char* takes);
void imu_argument(const py::object& imu, experiments::WalkInput& in);
std::string path_argument(const py::object& path, const char* name);
py::object to_python(const nlohmann::json& j);
std::string field_text(const std::string& key, const py::handle& v);
py::object parameter_value(const engine::ParameterInfo& p, double value_si);
const char* parameter_type(const engine::ParameterInfo& p);
py::dict parameter_dict(const engine::Algorithm& a);
std::vector<std::string> assignments_of(std::initializer_list<const py::dict*> dicts);
void warn_all(const std::vector<std::string>& warnings);
py::list algorithms();
std::shared_ptr<Recording> load(const Any<PathTag>& path, const Any<FormatTag>& format_arg, const Any<ImuTag>& imu,
                                const Any<OptionalTextTag>& config_arg, const Any<OptionalNumberTag>& true_length_arg,
                                const Any<FlagTag>& strict_time_arg);
py::object sweep(const std::filesystem::path& config_path, const std::optional<std::filesystem::path>& out,
                 std::size_t threads);
py::list simulate(const std::string& config, int walks, std::uint64_t seed, int imu, const std::string& regime,
                  double length_m);
Result run(const Any<TextTag>& algorithm_arg, const Any<RecordingTag>& recording_arg,
           const std::optional<Any<PathTag>>& params_file, const Any<ParamsTag>& params_arg, const py::kwargs& kwargs);
py::dict configured_parameters(const Any<TextTag>& algorithm_arg, const Any<ParamsTag>& params_arg);

void bind_recording(py::module_& m);  ///< Recording (recording.cpp)
void bind_result(py::module_& m);     ///< Result (result.cpp)
void bind_truth(py::module_& m);      ///< the kinds of ground truth (truth.cpp)
void bind_stats(py::module_& m);      ///< pdrbench._core.stats (stats.cpp)

}  // namespace pdr::python
