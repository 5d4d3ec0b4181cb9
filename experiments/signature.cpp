#include "experiments/signature.hpp"

#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>

#include "engine/ins/alignment.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "engine/registry.hpp"
#include "engine/ins/strapdown.hpp"
#include "stats/descriptive.hpp"

namespace pdr::experiments {

namespace {
using engine::Vec3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kG = engine::kReferenceGravity;

/// R's type-7 quantile (stats::quantile_sorted) of the values that are not NaN; NaN when none is.
double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  return stats::quantile_sorted(v, q);
}
double median(std::vector<double> v) { return quantile(std::move(v), 0.5); }
double wrap(double a) { return std::remainder(a, 2.0 * engine::kPi); }

struct Run {
  std::size_t begin, end;
};  // stance samples [begin, end)

std::vector<Run> stance_runs(const std::vector<std::uint8_t>& s) {
  std::vector<Run> runs;
  for (std::size_t k = 0; k < s.size();) {
    if (!s[k]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < s.size() && s[e]) ++e;
    runs.push_back({k, e});
    k = e;
  }
  return runs;
}

// Table order; keep in step with the values pushed in measure_signature.
const std::vector<SignatureQuantity> kQuantities{
    {"strides", "1", "strides per walk (foot-flat to foot-flat)"},
    {"heading_change_deg", "deg", "total heading change (integrated attitude, foot-flat to foot-flat)"},
    {"speed_mps", "m/s", "walking speed = true length / walking time"},
    {"stride_time_median_s", "s", "stride time, median"},
    {"stride_time_sd_s", "s", "stride time spread within the walk (sd)"},
    {"cadence_spm", "steps/min", "cadence = 120 / median stride time"},
    {"stride_straight_m", "m", "stride length, straight strides (ZUPT)"},
    {"stride_turn_m", "m", "stride length, turn strides (|foot yaw| > 25 deg)"},
    {"stride_first_m", "m", "first stride length"},
    {"stride_last_m", "m", "last stride length"},
    {"walking_time_s", "s", "walking time"},
    {"stand_start_s", "s", "standing at the start"},
    {"stand_end_s", "s", "standing at the end"},
    {"stance_fraction", "1", "stance fraction of the walking time (detector)"},
    {"foot_flat_s", "s", "foot-flat duration, median"},
    {"gyro_y_energy", "1", "share of the gyro energy on y"},
    {"body_x_heading_deg", "deg", "|angle| between body x and the first side"},
    {"gy_toe_off_dps", "deg/s", "gyro y toe-off peak"},
    {"gy_toe_off_t_s", "s", "... its time after foot-flat ends"},
    {"gy_swing_min_dps", "deg/s", "gyro y mid-swing minimum"},
    {"gy_swing_min_t_s", "s", "... its time"},
    {"gy_loading_dps", "deg/s", "gyro y loading peak"},
    {"gy_loading_t_s", "s", "... its time"},
    {"next_flat_t_s", "s", "next foot-flat after foot-flat ends"},
    {"peak_w_dps", "deg/s", "per-stride peak |w|, median"},
    {"peak_wx_dps", "deg/s", "per-stride peak |w_x|, straight strides"},
    {"peak_wz_dps", "deg/s", "per-stride peak |w_z|, straight strides"},
    {"turn_yaw_rate_dps", "deg/s", "per-stride peak yaw rate, turn strides"},
    {"pitch_toe_off_deg", "deg", "foot pitch at toe-off (integrated gyro y, nose up +)"},
    {"pitch_heel_strike_deg", "deg", "foot pitch at heel strike"},
    {"peak_a_median_g", "g", "per-stride peak |a|, median"},
    {"peak_a_p90_g", "g", "per-stride peak |a|, p90"},
    {"peak_axis_a_g", "g", "per-stride peak single-axis |a|, p90"},
    {"clipped_gyro_per_stride", "1", "samples with a saturated gyro axis per stride"},
    {"clipped_accel_per_stride", "1", "samples with a saturated accel axis per stride"},
    {"noise_ax_mg", "mg", "white noise per sample at rest, accel x"},
    {"noise_ay_mg", "mg", "... accel y"},
    {"noise_az_mg", "mg", "... accel z"},
    {"noise_gyro_dps", "deg/s", "... gyro (mean of the axes)"},
    {"gyro_bias_min_dps", "deg/s", "turn-on gyro bias at rest, smallest axis"},
    {"gyro_bias_max_dps", "deg/s", "... largest axis"},
    {"accel_norm_rest_mps2", "m/s^2", "norm of a at rest"},
    {"late_steps_fraction", "1", "timestamp steps above 1.05 x the median step (10 ms)"},
    {"max_step_ms", "ms", "largest timestamp step"},
    {"path_long_m", "m", "ZUPT path extent along the first side"},
    {"path_short_m", "m", "... across it"},
    {"swing_speed_mps", "m/s", "per-stride peak foot speed (ZUPT), median"},
    {"foot_rise_m", "m", "per-stride foot rise (ZUPT), median"},
    {"hook_m", "m", "per-stride backward travel along the stride (ZUPT), median"},
    {"signed_ed", "1", "signed ED of the ZUPT path, (true length - path length) / true length"},
};
}  // namespace

const std::vector<SignatureQuantity>& signature_quantities() { return kQuantities; }

std::vector<double> measure_signature(const datasets::Recording& rec) {
  return measure_signature(rec, *engine::make_algorithm("9IEZ"));
}

std::vector<double> measure_signature(const datasets::Recording& rec, const engine::Algorithm& zupt) {
  std::vector<double> out;
  out.reserve(kQuantities.size());
  const auto& x = rec.samples;
  const auto result = zupt.run(x);
  if (!result.ok() || x.size() < 300) return std::vector<double>(kQuantities.size(), kNaN);
  const auto runs = stance_runs(result.diag.stance);
  if (runs.size() < 4) return std::vector<double>(kQuantities.size(), kNaN);
  const auto& p = result.n_pos;
  const std::size_t R = runs.size();
  std::vector<double> steps_ms;
  for (std::size_t i = 1; i < x.size(); ++i) steps_ms.push_back((x[i].t_s - x[i - 1].t_s) * 1e3);
  const double step_ms = median(steps_ms);
  auto t = [&](std::size_t k) { return x[std::min(k, x.size() - 1)].t_s; };

  // Per stride k (0 .. R-2): motion [runs[k].end, runs[k+1].begin).
  struct S {
    double len, yaw, time, peak_w, peak_wx, peak_wz, yaw_rate, a, a_axis, pmin, pmax, speed, rise, hook;
    double gy[7];
  };
  std::vector<S> st;
  std::vector<Vec3> P;
  for (const auto& r : runs) {
    Vec3 m = Vec3::Zero();
    for (std::size_t k = r.begin; k < r.end; ++k) m += p[k];
    P.push_back(m / static_cast<double>(r.end - r.begin));
  }
  // Attitude by plain integration from the static alignment (gyro bias from the first rest):
  // heading at each foot-flat and the yaw rate in the navigation frame.
  const auto align = engine::align_static(x, engine::kDefaultAlignment);
  std::vector<engine::Mat3> C(x.size());
  C[0] = align.C_nb;
  for (std::size_t k = 1; k < x.size(); ++k)
    C[k] = engine::rotation_update(C[k - 1], x[k].b_omega - align.b_gyro, x[k].t_s - x[k - 1].t_s);
  std::vector<double> yaw_at;
  for (const auto& r : runs) {
    const auto& c = C[(r.begin + r.end) / 2];
    yaw_at.push_back(std::atan2(c(1, 0), c(0, 0)));
  }
  for (std::size_t k = 0; k + 1 < R; ++k) {
    const std::size_t b = runs[k].end, e = runs[k + 1].begin;
    S s{};
    s.yaw = wrap(yaw_at[k + 1] - yaw_at[k]);
    s.len = (P[k + 1] - P[k]).head<2>().norm();
    // Backward travel along the stride, mid-stance to mid-stance: the footfall's hook, where the
    // first ZUPT pulls back the velocity error of the swing (the true foot path has almost none).
    const Vec3 along = s.len > 0.0 ? Vec3((P[k + 1] - P[k]) / s.len) : Vec3::Zero();
    for (std::size_t i = (runs[k].begin + runs[k].end) / 2; i + 1 < (runs[k + 1].begin + runs[k + 1].end) / 2; ++i)
      s.hook += std::max(0.0, -(p[i + 1] - p[i]).head<2>().dot(along.head<2>()));
    s.time = k + 2 < R ? t(runs[k + 1].end) - t(b) : kNaN;
    double cum = 0.0, gmax = -1e9, gmin = 1e9;
    std::size_t imax = b, imin = b;
    for (std::size_t i = b; i < e; ++i) {
      const double dt = t(i + 1) - t(i);
      const Vec3& w = x[i].b_omega;
      cum += w.y() * dt;
      s.pmin = std::min(s.pmin, -cum);
      s.pmax = std::max(s.pmax, -cum);
      s.peak_w = std::max(s.peak_w, w.norm());
      s.peak_wx = std::max(s.peak_wx, std::abs(w.x()));
      s.peak_wz = std::max(s.peak_wz, std::abs(w.z()));
      s.yaw_rate = std::max(s.yaw_rate, std::abs((C[i] * (w - align.b_gyro)).z()));
      s.a = std::max(s.a, x[i].b_f.norm());
      s.a_axis = std::max(s.a_axis, x[i].b_f.cwiseAbs().maxCoeff());
      if (i > b && dt * 1e3 > 0.5 * step_ms)  // not over x-io's duplicated rows
        s.speed = std::max(s.speed, (p[i] - p[i - 1]).head<2>().norm() / dt);
      s.rise = std::max(s.rise, p[i].z() - P[k].z());
      if (i < b + (e - b) * 45 / 100 && w.y() > gmax) gmax = w.y(), imax = i;
    }
    for (std::size_t i = imax; i < e; ++i)
      if (x[i].b_omega.y() < gmin) gmin = x[i].b_omega.y(), imin = i;
    double gload = -1e9;
    std::size_t iload = imin;
    for (std::size_t i = imin; i < e; ++i)
      if (x[i].b_omega.y() > gload) gload = x[i].b_omega.y(), iload = i;
    const double gyv[7] = {gmax * engine::kDegPerRad,
                           t(imax) - t(b),
                           gmin * engine::kDegPerRad,
                           t(imin) - t(b),
                           gload * engine::kDegPerRad,
                           t(iload) - t(b),
                           t(e) - t(b)};
    std::copy(std::begin(gyv), std::end(gyv), s.gy);
    st.push_back(s);
  }
  const std::size_t n = st.size();
  auto collect = [&](auto pick, auto keep) {
    std::vector<double> v;
    for (std::size_t k = 0; k < n; ++k)
      if (keep(k)) v.push_back(pick(st[k]));
    return v;
  };
  auto all = [](std::size_t) { return true; };
  auto inner = [&](std::size_t k) { return k > 0 && k + 1 < n; };
  auto is_turn = [&](std::size_t k) { return std::abs(st[k].yaw) > 25.0 / engine::kDegPerRad; };
  auto straight = [&](std::size_t k) { return inner(k) && std::abs(st[k].yaw) < 10.0 / engine::kDegPerRad; };

  double heading = 0.0;
  for (const auto& s : st) heading += s.yaw;
  const double walking = t(runs.back().begin) - t(runs.front().end);
  const auto times = collect([](const S& s) { return s.time; }, [&](std::size_t k) { return k + 1 < n; });
  double tm = 0.0, tsd = 0.0;
  for (double v : times) tm += v;
  tm /= static_cast<double>(times.size());
  for (double v : times) tsd += (v - tm) * (v - tm);
  tsd = std::sqrt(tsd / static_cast<double>(std::max<std::size_t>(1, times.size() - 1)));
  const double t_med = median(times);

  out.push_back(static_cast<double>(n));
  out.push_back(heading * engine::kDegPerRad);
  out.push_back(rec.true_length_m.value_or(std::numeric_limits<double>::quiet_NaN()) / walking);  // NaN: no length
  out.push_back(t_med);
  out.push_back(tsd);
  out.push_back(120.0 / t_med);
  out.push_back(median(collect([](const S& s) { return s.len; }, straight)));
  out.push_back(
      median(collect([](const S& s) { return s.len; }, [&](std::size_t k) { return inner(k) && is_turn(k); })));
  out.push_back(st.front().len);
  out.push_back(st.back().len);
  out.push_back(walking);
  out.push_back(t(runs.front().end) - t(0));
  out.push_back(t(x.size() - 1) - t(runs.back().begin));
  std::size_t stance_walking = 0;
  std::vector<double> flats;
  for (std::size_t r = 1; r + 1 < R; ++r) {
    stance_walking += runs[r].end - runs[r].begin;
    flats.push_back(t(runs[r].end) - t(runs[r].begin));
  }
  out.push_back(static_cast<double>(stance_walking) / static_cast<double>(runs.back().begin - runs.front().end));
  out.push_back(median(flats));
  double ey = 0.0, eall = 0.0;
  for (std::size_t i = runs.front().end; i < runs.back().begin; ++i) {
    ey += x[i].b_omega.y() * x[i].b_omega.y();
    eall += x[i].b_omega.squaredNorm();
  }
  out.push_back(ey / eall);
  std::size_t first_turn = 1;
  while (first_turn < n && !is_turn(first_turn)) ++first_turn;
  const Vec3 side = P[first_turn] - P[0];
  out.push_back(std::abs(std::atan2(side.y(), side.x())) * engine::kDegPerRad);
  for (int j = 0; j < 7; ++j) out.push_back(median(collect([j](const S& s) { return s.gy[j]; }, inner)));
  out.push_back(median(collect([](const S& s) { return s.peak_w * engine::kDegPerRad; }, all)));
  out.push_back(median(collect([](const S& s) { return s.peak_wx * engine::kDegPerRad; }, straight)));
  out.push_back(median(collect([](const S& s) { return s.peak_wz * engine::kDegPerRad; }, straight)));
  out.push_back(median(
      collect([](const S& s) { return s.yaw_rate * engine::kDegPerRad; }, [&](std::size_t k) { return is_turn(k); })));
  out.push_back(median(collect([](const S& s) { return s.pmin * engine::kDegPerRad; }, inner)));
  out.push_back(median(collect([](const S& s) { return s.pmax * engine::kDegPerRad; }, inner)));
  const auto peak_a = collect([](const S& s) { return s.a / kG; }, all);
  out.push_back(median(peak_a));
  out.push_back(quantile(peak_a, 0.9));
  out.push_back(quantile(collect([](const S& s) { return s.a_axis / kG; }, all), 0.9));
  out.push_back(static_cast<double>(rec.clipped.gyro_samples) / static_cast<double>(n));
  out.push_back(static_cast<double>(rec.clipped.accel_samples) / static_cast<double>(n));

  // Noise and offsets over the leading rest (up to 150 samples of the first stance run).
  const std::size_t rest = std::min<std::size_t>(150, runs.front().end);
  Vec3 da2 = Vec3::Zero(), dw2 = Vec3::Zero(), a_mean = Vec3::Zero(), w_mean = Vec3::Zero();
  for (std::size_t i = 0; i < rest; ++i) {
    a_mean += x[i].b_f / static_cast<double>(rest);
    w_mean += x[i].b_omega / static_cast<double>(rest);
    if (i > 0) {
      da2 += (x[i].b_f - x[i - 1].b_f).cwiseAbs2();
      dw2 += (x[i].b_omega - x[i - 1].b_omega).cwiseAbs2();
    }
  }
  const double m = 2.0 * static_cast<double>(rest - 1);
  for (int i = 0; i < 3; ++i) out.push_back(std::sqrt(da2[i] / m) / kG * 1e3);
  out.push_back((dw2 / m).cwiseSqrt().mean() * engine::kDegPerRad);
  out.push_back(w_mean.minCoeff() * engine::kDegPerRad);
  out.push_back(w_mean.maxCoeff() * engine::kDegPerRad);
  out.push_back(a_mean.norm());
  const double late_ms = 1.05 * step_ms;
  std::size_t late = 0;
  double max_step = 0.0;
  for (double step : steps_ms) {
    late += step > late_ms;
    max_step = std::max(max_step, step);
  }
  out.push_back(static_cast<double>(late) / static_cast<double>(x.size() - 1));
  out.push_back(max_step);
  const double h0 = std::atan2(side.y(), side.x());
  double lo_a = 1e9, hi_a = -1e9, lo_c = 1e9, hi_c = -1e9;
  for (const auto& q : p) {
    const double a = std::cos(h0) * q.x() + std::sin(h0) * q.y(), c = -std::sin(h0) * q.x() + std::cos(h0) * q.y();
    lo_a = std::min(lo_a, a), hi_a = std::max(hi_a, a), lo_c = std::min(lo_c, c), hi_c = std::max(hi_c, c);
  }
  out.push_back(hi_a - lo_a);
  out.push_back(hi_c - lo_c);
  out.push_back(median(collect([](const S& s) { return s.speed; }, inner)));
  out.push_back(median(collect([](const S& s) { return s.rise; }, inner)));
  out.push_back(median(collect([](const S& s) { return s.hook; }, inner)));
  out.push_back(engine::compute_metrics(p, rec.true_length_m).ED.value_or(std::numeric_limits<double>::quiet_NaN()));
  return out;
}

SignatureSummary summarize_signatures(const std::vector<std::vector<double>>& per) {
  SignatureSummary s;
  const std::size_t q = kQuantities.size();
  for (std::size_t j = 0; j < q; ++j) {
    std::vector<double> v;
    for (const auto& r : per)
      if (j < r.size() && !std::isnan(r[j])) v.push_back(r[j]);
    s.count.push_back(v.size());
    s.median.push_back(median(v));
    s.min.push_back(v.empty() ? kNaN : *std::min_element(v.begin(), v.end()));
    s.max.push_back(v.empty() ? kNaN : *std::max_element(v.begin(), v.end()));
  }
  return s;
}

}  // namespace pdr::experiments
