// The kinds of ground truth.
#include "experiments/python/bindings.hpp"

namespace pdr::python {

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

}  // namespace pdr::python
