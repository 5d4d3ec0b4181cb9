#pragma once
// Family-wise corrections and effect sizes.
#include <span>
#include <vector>

namespace pdr::stats {

/// Holm's step-down adjusted p-values (R's p.adjust(p, "holm")), in input order.
std::vector<double> holm_adjust(std::span<const double> p);

/// Hedges' g: Cohen's d with pooled sd, times the small-sample correction J = 1 - 3/(4(na+nb)-9).
double hedges_g(std::span<const double> a, std::span<const double> b);

}  // namespace pdr::stats
