#pragma once
// The quantities of the real walks' table (docs/methods/simulator.md s1), measured the same way
// on any recording (real or simulated): stance from the paper's detector (docs/methods/iez-filters.md s3),
// strides from one foot-flat to the next, positions from 9IEZ (the ZUPT solution).
// Late timestamp steps are those above 1.05 times the median step (10 ms files: above 10 ms).
// It runs an algorithm over a recording and summarises with stats/, so it lives in experiments/.
#include <string>
#include <vector>

#include "datasets/recording.hpp"
#include "engine/algorithm.hpp"

namespace pdr::experiments {

struct SignatureQuantity {
  std::string key;  ///< e.g. "stride_time_median_s"
  std::string unit;
  std::string doc;  ///< the row of docs/methods/simulator.md s1 it measures
};

/// Every quantity measured, in table order.
const std::vector<SignatureQuantity>& signature_quantities();

/// One value per signature_quantities() entry (NaN where a recording cannot give it). Stance
/// and positions come from `zupt` (9IEZ, set up for the recording's format: another rate
/// needs the format's detector window and alignment length); the default is 9IEZ as the paper.
std::vector<double> measure_signature(const datasets::Recording& rec, const engine::Algorithm& zupt);
std::vector<double> measure_signature(const datasets::Recording& rec);

/// Median, min and max over recordings, NaNs skipped (count = values used).
struct SignatureSummary {
  std::vector<double> median, min, max;
  std::vector<std::size_t> count;
};
SignatureSummary summarize_signatures(const std::vector<std::vector<double>>& per_recording);

}  // namespace pdr::experiments
