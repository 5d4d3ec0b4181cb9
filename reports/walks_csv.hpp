#pragma once
// walks.csv: one row per walk and algorithm, ready for pandas or R (failed runs keep their row,
// with empty metrics and the failure reason).
#include <string>

#include "reports/sweep.hpp"

namespace pdr::reports {

std::string walks_csv(const SweepResults& r);

}  // namespace pdr::reports
