#pragma once
// Outlier removal, docs/methods/iez-filters.md s9: one pass per group, auditable.
#include <cstddef>
#include <span>
#include <vector>

namespace pdr::stats {

enum class OutlierRule {
  kNone,       ///< keep everything
  kMeanSd,     ///< drop |x - mean| > k * sd (sd with n - 1): the paper's 3-sigma rule
  kMedianMad,  ///< drop |x - median| > k * 1.4826 * MAD (robust variant)
};

struct OutlierSettings {
  OutlierRule rule = OutlierRule::kMeanSd;
  double k = 3.0;
};
inline constexpr OutlierSettings kDefaultOutliers{};

struct OutlierResult {
  std::vector<double> kept;                ///< in input order
  std::vector<std::size_t> removed_index;  ///< indices into the input, ascending
  std::vector<double> removed_values;
  double center = 0.0;  ///< mean or median used
  double scale = 0.0;   ///< sd or 1.4826 MAD used
};

OutlierResult remove_outliers(std::span<const double> x, const OutlierSettings& s = kDefaultOutliers);

}  // namespace pdr::stats
