#pragma once
// Family-wise corrections of p-values.
#include <span>
#include <vector>

namespace pdr::stats {

/// Holm's step-down adjusted p-values (R's p.adjust(p, "holm")), in input order.
std::vector<double> holm_adjust(std::span<const double> p);

}  // namespace pdr::stats
