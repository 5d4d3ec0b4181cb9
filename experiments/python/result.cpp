// pdrbench.Result: run(), the aligned estimate and its DataFrame.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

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
void bind_result(py::module_& m) {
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
            const engine::Mat3 C = r.run.C_nb_final();
            py::array_t<double> a({3, 3});
            auto v = a.mutable_unchecked<2>();
            for (py::ssize_t i = 0; i < 3; ++i)
              for (py::ssize_t j = 0; j < 3; ++j) v(i, j) = C(i, j);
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
}

}  // namespace pdr::python
