#pragma once
// Range emulation: from a recording made with wider full-scale ranges, what a
// narrower configuration would have recorded - the same physical walk, clipped at the narrower
// limits and requantised with its LSB (docs/methods/mpu6050.md s2). The emulated counts keep the wider
// range's physical resolution (coarser than a real narrow-range recording) and its noise.
#include <vector>

#include "datasets/formats/iez_csv.hpp"
#include "datasets/recording.hpp"

namespace pdr::datasets::sim {

/// True when every range of `to` is at most that of `from` (emulation only narrows).
bool can_emulate(engine::RangeConfig from, engine::RangeConfig to);

/// Counts of both IMUs recorded at `from`, as `to` would have recorded them:
/// round(counts * LSB_to / LSB_from), then int16 clipping. A saturated source count stays
/// saturated. Throws std::invalid_argument when `to` is wider than `from`.
std::vector<IezRow> emulate_ranges(const std::vector<IezRow>& rows, engine::RangeConfig from, engine::RangeConfig to);

/// The same on an SI recording whose configuration is known; clip counts are recomputed and
/// the id gets "@C<a><g>". Throws std::invalid_argument without a configuration or when `to`
/// is wider.
Recording emulate_ranges(const Recording& rec, engine::RangeConfig to);

}  // namespace pdr::datasets::sim
