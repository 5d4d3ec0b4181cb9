// The module pdrbench._core: its functions, and each bound type from its own file.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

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
  bind_recording(m);
  bind_result(m);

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
