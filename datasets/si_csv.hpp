#pragma once
// Plain SI CSV for users' own data: a header naming t (s), ax ay az (m/s^2), gx gy gz (rad/s)
// in any order; extra columns are ignored.
#include <string>
#include <string_view>

#include "datasets/recording.hpp"

namespace pdr::datasets {

Recording parse_si_csv(std::string_view text, const std::string& name);
Recording load_si_recording(const std::string& path);

}  // namespace pdr::datasets
