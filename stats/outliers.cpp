// One-pass outlier removal of docs/methods/iez-filters.md s9: the centre and scale are computed once
// from the whole group, then every value farther than k scales from the centre is dropped.
#include "stats/outliers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "stats/descriptive.hpp"

namespace pdr::stats {

namespace {
constexpr double kMadToSd = 1.4826;  // MAD of a normal sample estimates 0.6745 sd (R's mad())

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return quantile_sorted(v, 0.5);
}
}  // namespace

OutlierResult remove_outliers(std::span<const double> x, const OutlierSettings& s) {
  if (!(s.k > 0.0) || !std::isfinite(s.k)) throw std::invalid_argument("outlier removal: k must be a positive number");
  require_finite(x, "outlier removal");
  OutlierResult r;
  switch (s.rule) {
    case OutlierRule::kNone:
      break;
    case OutlierRule::kMeanSd:
      r.center = x.empty() ? 0.0 : mean(x);
      r.scale = x.size() < 2 ? 0.0 : std::sqrt(variance(x));
      break;
    case OutlierRule::kMedianMad: {
      r.center = x.empty() ? 0.0 : median_of({x.begin(), x.end()});
      std::vector<double> dev;
      dev.reserve(x.size());
      for (double v : x) dev.push_back(std::abs(v - r.center));
      r.scale = x.empty() ? 0.0 : kMadToSd * median_of(std::move(dev));
      break;
    }
  }
  // A zero scale (constant group, n < 2, or MAD = 0) defines no outliers: keep everything.
  const bool active = s.rule != OutlierRule::kNone && r.scale > 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (active && std::abs(x[i] - r.center) > s.k * r.scale) {
      r.removed_index.push_back(i);
      r.removed_values.push_back(x[i]);
    } else {
      r.kept.push_back(x[i]);
    }
  }
  return r;
}

}  // namespace pdr::stats
