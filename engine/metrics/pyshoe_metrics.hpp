#pragma once
// PyShoe's trajectory metric (Wagstaff, Peretroukhin and Kelly, utiasSTARS/pyshoe util.py):
// align_plots' heading alignment (docs/methods/pyshoe.md s6) and compute_error's ARMSE (s7), exactly as the
// code runs, quirks included. Pure functions on plain position vectors.
#include <cstddef>
#include <vector>

#include "engine/types.hpp"

namespace pdr::engine {

struct PyshoeAlignSettings {
  double dist_m = 0.8;               ///< horizontal distance from the start that fixes the heading [m]
  std::size_t fallback_index = 300;  ///< index used when the estimate never gets that far
};
inline constexpr PyshoeAlignSettings kDefaultPyshoeAlign{};

struct PyshoeAlignment {
  std::size_t index = 0;       ///< ind: the sample whose directions are matched
  bool fallback = false;       ///< max distance < dist_m: index is the fallback
  double angle_rad = 0.0;      ///< counter-clockwise rotation applied to the estimate
  std::vector<Vec3> estimate;  ///< x_al: estimate - estimate[0], rotated; z of sample `index` zeroed
  std::vector<Vec3> truth;     ///< gt_al: truth - truth[0]; z of sample `index` zeroed
};

/// docs/methods/pyshoe.md s6. `estimate` and `truth` are z-up, one row per sample, same length, which must
/// exceed the fallback index (checked by the caller: PyShoe itself would index out of range).
PyshoeAlignment pyshoe_align(const std::vector<Vec3>& estimate, const std::vector<Vec3>& truth,
                             const PyshoeAlignSettings& s = kDefaultPyshoeAlign);

/// docs/methods/pyshoe.md s7: mean over all samples of sqrt(mean over the first `dims` (2 or 3) axes of e^2).
double pyshoe_armse(const std::vector<Vec3>& aligned_estimate, const std::vector<Vec3>& aligned_truth, int dims);

/// numpy's round(x, 3): rint(1000 x) / 1000, halves to even (PyShoe's reported figure).
double round_mm(double x);

struct PyshoeScore {
  std::size_t align_index = 0;
  bool fallback = false;
  double armse_2d_m = 0.0, armse_3d_m = 0.0;  ///< unrounded
  double armse_2d_rounded_m = 0.0, armse_3d_rounded_m = 0.0;
};

/// Alignment then both ARMSE, as PyShoe scores one run.
PyshoeScore pyshoe_score(const std::vector<Vec3>& estimate, const std::vector<Vec3>& truth,
                         const PyshoeAlignSettings& s = kDefaultPyshoeAlign);

}  // namespace pdr::engine
