#include "reports/walks_csv.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <vector>

#include "reports/tables.hpp"

namespace pdr::reports {

namespace {

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

/// Shortest text that reads back to the same double; empty for NaN.
std::string num(double x) {
  if (!std::isfinite(x)) return "";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

/// The ground-truth figures of every kind (reports/tables.hpp field_metrics) but the ARMSE, which
/// has columns of its own (listed files carry it without a catalog truth), and EP, abs_ED above.
std::vector<std::string> truth_columns() {
  std::vector<std::string> out;
  for (const char* kind : {"trajectory", "footsteps", "closed_loop"})
    for (const auto& key : field_metrics(kind))
      if (key != "armse_2d_m" && key != "armse_3d_m") out.push_back(key);
  return out;
}

std::string opt(const std::optional<double>& x) { return x ? num(*x) : ""; }

}  // namespace

std::string walks_csv(const SweepResults& r) {
  const auto truth = truth_columns();
  std::string s =
      "job,algorithm,algorithm_id,config,walk,dataset,imu,samples,true_length_m,EP,ED,abs_ED,distance_m,"
      "displacement_m,stationary_fraction,clipped_accel_samples,clipped_gyro_samples,detector,grid_base,grid_value,"
      "truth_kind,armse_2d_m,armse_3d_m,stored_armse_2d_m";
  for (const auto& t : truth) s += ',' + t;
  s += ",failure\n";
  for (const auto& w : r.walks) {
    const bool ok = w.ok();
    s += std::to_string(w.job) + ',' + quoted(w.algorithm) + ',' + quoted(w.algorithm_id) + ',' + w.config + ',' +
         quoted(w.walk) + ',' + w.dataset + ',' + std::to_string(w.imu) + ',' + std::to_string(w.samples) + ',' +
         opt(w.true_length_m) + ',' + (ok ? opt(w.EP) : "") + ',' + (ok ? opt(w.ED) : "") + ',' +
         (ok && w.ED ? num(std::abs(*w.ED)) : "") + ',' + (ok ? num(w.distance_m) : "") + ',' +
         (ok ? num(w.displacement_m) : "") + ',' + (ok ? num(w.stationary_fraction) : "") + ',' +
         std::to_string(w.clipped_accel) + ',' + std::to_string(w.clipped_gyro) + ',' + quoted(w.detector) + ',' +
         quoted(w.grid_base) + ',' + quoted(w.grid_value) + ',' + w.truth_kind + ',' + (ok ? opt(w.armse_2d_m) : "") +
         ',' + (ok ? opt(w.armse_3d_m) : "") + ',' + opt(w.stored_armse_2d_m);
    for (const auto& t : truth) s += ',' + (ok ? opt(w.truth_value(t)) : std::string());
    s += ',' + quoted(w.failure) + '\n';
  }
  return s;
}

}  // namespace pdr::reports
