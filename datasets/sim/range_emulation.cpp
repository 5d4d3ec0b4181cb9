#include "datasets/sim/range_emulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pdr::datasets::sim {

namespace {
std::int32_t requantise(std::int32_t c, double ratio) {
  if (engine::is_saturated(c)) return c < 0 ? engine::kCountMin : engine::kCountMax;
  const double v = std::round(static_cast<double>(c) * ratio);
  return static_cast<std::int32_t>(
      std::clamp(v, static_cast<double>(engine::kCountMin), static_cast<double>(engine::kCountMax)));
}
void check(engine::RangeConfig from, engine::RangeConfig to) {
  if (!can_emulate(from, to))
    throw std::invalid_argument("cannot emulate " + engine::config_code(to) + " from " + engine::config_code(from) +
                                ": emulation only narrows the ranges");
}
}  // namespace

bool can_emulate(engine::RangeConfig from, engine::RangeConfig to) {
  return to.accel <= from.accel && to.gyro <= from.gyro;
}

std::vector<IezRow> emulate_ranges(const std::vector<IezRow>& rows, engine::RangeConfig from, engine::RangeConfig to) {
  check(from, to);
  const double ra = engine::kAccelLsbPerG[static_cast<std::size_t>(to.accel)] /
                    engine::kAccelLsbPerG[static_cast<std::size_t>(from.accel)];
  const double rg = engine::kGyroLsbPerDps[static_cast<std::size_t>(to.gyro)] /
                    engine::kGyroLsbPerDps[static_cast<std::size_t>(from.gyro)];
  std::vector<IezRow> out = rows;
  for (auto& r : out)
    for (std::size_t i = 0; i < 12; ++i) r.counts[i] = requantise(r.counts[i], (i % 6) < 3 ? ra : rg);
  return out;
}

Recording emulate_ranges(const Recording& rec, engine::RangeConfig to) {
  if (!rec.config) throw std::invalid_argument(rec.id + ": range emulation needs the recording's configuration");
  check(*rec.config, to);
  std::vector<IezRow> rows(rec.samples.size());
  const auto a = static_cast<std::size_t>(rec.config->accel), g = static_cast<std::size_t>(rec.config->gyro);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& s = rec.samples[k];
    rows[k].t_ms = std::llround(s.t_s * 1e3);
    for (int i = 0; i < 3; ++i) {  // back to the source counts (exact: they were counts)
      const auto ia = static_cast<std::size_t>(i);
      rows[k].counts[ia] =
          static_cast<std::int32_t>(std::lround(s.b_f[i] / engine::kReferenceGravity * engine::kAccelLsbPerG[a]));
      rows[k].counts[ia + 3] =
          static_cast<std::int32_t>(std::lround(s.b_omega[i] * 180.0 / engine::kPi * engine::kGyroLsbPerDps[g]));
    }
  }
  Recording out = datasets::to_recording(emulate_ranges(rows, *rec.config, to), 1, to, rec.source);
  out.id = rec.id + "@" + engine::config_code(to);
  out.imu = rec.imu;
  out.true_length_m = rec.true_length_m;
  return out;
}

}  // namespace pdr::datasets::sim
