#pragma once
// The text of a simulated walk's truth file, `<name>.truth.json` beside its prototype CSV
// (written by `pdrbench simulate` through reports/atomic_file.hpp).
#include <string>

#include "datasets/sim/simulated_dataset.hpp"

namespace pdr::datasets::sim {

/// JSON text of the truth: true length, start/end, true trajectory at the samples, the sensor
/// errors drawn (SI units, named in the keys).
std::string format_truth_json(const SimulatedWalk& walk, const SimulationRequest& request, int index);

}  // namespace pdr::datasets::sim
