#include "engine/metrics/pyshoe_metrics.hpp"

#include <cmath>

namespace pdr::engine {

PyshoeAlignment pyshoe_align(const std::vector<Vec3>& estimate, const std::vector<Vec3>& truth,
                             const PyshoeAlignSettings& s) {
  PyshoeAlignment a;
  const std::size_t n = estimate.size();
  a.estimate.resize(n);
  a.truth.resize(n);
  for (std::size_t k = 0; k < n; ++k) {  // s6.1: copies relative to the first sample
    a.estimate[k] = estimate[k] - estimate[0];
    a.truth[k] = truth[k] - truth[0];
  }
  // s6.2-3: distance from cumulative sums of successive differences (sequential, as numpy's
  // cumsum); entry j belongs to sample j+1 but indexes sample j (keep the off-by-one).
  double ex = 0.0, ey = 0.0;
  a.fallback = true;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    ex += a.estimate[j + 1].x() - a.estimate[j].x();
    ey += a.estimate[j + 1].y() - a.estimate[j].y();
    if (std::sqrt(ex * ex + ey * ey) >= s.dist_m) {
      a.index = j;
      a.fallback = false;
      break;
    }
  }
  if (a.fallback) a.index = s.fallback_index;
  // s6.4: the z of sample ind is zeroed in place in both (only the 3-D ARMSE sees it).
  a.estimate[a.index].z() = 0.0;
  a.truth[a.index].z() = 0.0;
  const Vec3& u = a.estimate[a.index];
  const Vec3& v = a.truth[a.index];
  // s6.5: upper clamp only; the sign from the z of u x v.
  double c =
      (u.x() * v.x() + u.y() * v.y() + u.z() * v.z()) / (std::sqrt(u.x() * u.x() + u.y() * u.y() + u.z() * u.z()) *
                                                         std::sqrt(v.x() * v.x() + v.y() * v.y() + v.z() * v.z()));
  if (c >= 1.0) c = 1.0;
  const double cross_z = u.x() * v.y() - u.y() * v.x();
  const double sigma = cross_z > 0.0 ? 1.0 : (cross_z < 0.0 ? -1.0 : 0.0);
  a.angle_rad = sigma * std::acos(c);
  // s6.6: rotate (x, y) counter-clockwise; z unchanged.
  const double ca = std::cos(a.angle_rad), sa = std::sin(a.angle_rad);
  for (auto& p : a.estimate) {
    const double x = p.x(), y = p.y();
    p.x() = ca * x - sa * y;
    p.y() = sa * x + ca * y;
  }
  return a;
}

double pyshoe_armse(const std::vector<Vec3>& est, const std::vector<Vec3>& truth, int dims) {
  // Compensated sum (Neumaier): within an ulp or two of numpy's pairwise mean.
  double sum = 0.0, comp = 0.0;
  for (std::size_t k = 0; k < est.size(); ++k) {
    const Vec3 e = est[k] - truth[k];
    double sq = e.x() * e.x() + e.y() * e.y();
    if (dims == 3) sq += e.z() * e.z();
    const double term = std::sqrt(sq / dims);
    const double t = sum + term;
    comp += std::abs(sum) >= std::abs(term) ? (sum - t) + term : (term - t) + sum;
    sum = t;
  }
  return est.empty() ? 0.0 : (sum + comp) / static_cast<double>(est.size());
}

double round_mm(double x) { return std::nearbyint(x * 1000.0) / 1000.0; }

PyshoeScore pyshoe_score(const std::vector<Vec3>& estimate, const std::vector<Vec3>& truth,
                         const PyshoeAlignSettings& s) {
  const auto a = pyshoe_align(estimate, truth, s);
  PyshoeScore out;
  out.align_index = a.index;
  out.fallback = a.fallback;
  out.armse_2d_m = pyshoe_armse(a.estimate, a.truth, 2);
  out.armse_3d_m = pyshoe_armse(a.estimate, a.truth, 3);
  out.armse_2d_rounded_m = round_mm(out.armse_2d_m);
  out.armse_3d_rounded_m = round_mm(out.armse_3d_m);
  return out;
}

}  // namespace pdr::engine
