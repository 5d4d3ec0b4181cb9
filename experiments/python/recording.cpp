// pdrbench.Recording: from arrays, load() and simulate().
#include "experiments/python/bindings.hpp"

#include "datasets/formats/csv_text.hpp"

namespace pdr::python {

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
  f.algorithm_settings = {{"dt", datasets::exact_decimal(step_s)}};
  if (ta) f.algorithm_settings.emplace_back("time.use_timestamps", "true");
  out->rec.facts = datasets::recording_facts(f);
  out->format = std::move(f);
  return out;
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

void bind_recording(py::module_& m) {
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
}

}  // namespace pdr::python
