#pragma once
// Writes a simulated walk: the prototype CSV and `<name>.truth.json` beside it.
#include <string>

#include "datasets/sim/simulated_dataset.hpp"

namespace pdr::datasets::sim {

/// JSON text of the truth: true length, start/end, true trajectory at the samples, the sensor
/// errors drawn (SI units, named in the keys).
std::string format_truth_json(const SimulatedWalk& walk, const SimulationRequest& request, int index);

/// Writes DIR/<name> and DIR/<name>.truth.json (each via a temporary file and a rename);
/// throws std::runtime_error naming the path when a write fails.
void write_walk(const SimulatedWalk& walk, const SimulationRequest& request, int index, const std::string& dir);

}  // namespace pdr::datasets::sim
