#include "datasets/sim/sim_writer.hpp"

#include <sstream>

namespace pdr::datasets::sim {

namespace {
void put_vec(std::ostream& o, const engine::Vec3& v) { o << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']'; }
void put_mat(std::ostream& o, const engine::Mat3& m) {
  o << '[';
  for (int i = 0; i < 3; ++i) {
    if (i) o << ", ";
    put_vec(o, m.row(i).transpose());
  }
  o << ']';
}
}  // namespace

std::string format_truth_json(const SimulatedWalk& w, const SimulationRequest& r, int index) {
  std::ostringstream o;
  o.precision(10);
  const WalkTruth& t = w.truth;
  o << "{\n  \"file\": \"" << w.name << "\",\n  \"generator\": \"pdrbench simulate\",\n"
    << "  \"config\": \"" << engine::config_code(r.config) << "\",\n  \"seed\": " << r.seed
    << ",\n  \"index\": " << index << ",\n  \"regime\": \"" << regime_name(r.regime) << "\""
    << (r.regime == Regime::kNormal ? ",\n  \"regime_note\": \"extrapolated beyond the real walks\"" : "")
    << ",\n  \"true_length_m\": " << t.length_m << ",\n  \"sensor_path_length_m\": " << t.path_length_m
    << ",\n  \"speed_mps\": " << t.speed_mps << ",\n  \"walking_time_s\": " << t.walking_time_s
    << ",\n  \"strides\": " << t.strides << ",\n  \"gravity_mps2\": " << w.path.gravity << ",\n  \"start_m\": ";
  put_vec(o, t.start);
  o << ",\n  \"end_m\": ";
  put_vec(o, t.end);
  o << ",\n  \"imu\": [";
  for (std::size_t i = 0; i < 2; ++i) {
    const ImuErrors& e = w.errors[i];
    o << (i ? ",\n" : "\n") << "    {\"imu\": " << i + 1 << ", \"C_fb\": ";
    put_mat(o, e.C_fb);
    o << ", \"accel_matrix\": ";
    put_mat(o, e.accel_matrix);
    o << ", \"gyro_matrix\": ";
    put_mat(o, e.gyro_matrix);
    o << ", \"accel_offset_mps2\": ";
    put_vec(o, e.accel_offset);
    o << ", \"gyro_bias_radps\": ";
    put_vec(o, e.gyro_bias);
    o << ", \"gyro_g_sensitivity_radps_per_mps2\": ";
    put_vec(o, e.gyro_g_sensitivity.diagonal());
    o << ", \"gyro_drift_rw_radps_per_sqrt_s\": " << e.gyro_drift_rw << ", \"accel_noise_mps2\": ";
    put_vec(o, e.accel_noise);
    o << ", \"gyro_noise_radps\": " << e.gyro_noise << "}";
  }
  o << "\n  ],\n  \"trajectory\": {\"columns\": [\"t_s\", \"x_m\", \"y_m\", \"z_m\"], \"rows\": [";
  o.precision(6);
  for (std::size_t k = 0; k < t.t_s.size(); ++k)
    o << (k ? ",\n    " : "\n    ") << '[' << t.t_s[k] << ", " << t.n_pos[k].x() << ", " << t.n_pos[k].y() << ", "
      << t.n_pos[k].z() << ']';
  o << "\n  ]}\n}\n";
  return std::move(o).str();
}

}  // namespace pdr::datasets::sim
