#pragma once
// Timestamp sanity of a loaded recording. A step backwards or a jump over many
// nominal steps (lost samples, a logger pause) is reported by the loader: a warning on stderr
// naming file:line and the gap, or an InputError with LoadOptions::strict_timestamps.
// Duplicated timestamps (step 0) are not reported here: x-io files have them by design and the
// engine's time-step policy (engine/ins/time_step.hpp) decides what they mean.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "datasets/formats/csv_format.hpp"
#include "datasets/recording.hpp"

namespace pdr::datasets {

/// A step longer than this many nominal steps is a jump. The real walks stay far below it
/// (prototype: steps up to 24 ms at 10 ms; x-io: up to 17.6 ms at 2.5 ms).
inline constexpr double kJumpSteps = 10.0;

struct TimestampProblem {
  std::size_t sample = 0;  ///< index k of the sample ending the step
  double step_s = 0.0;     ///< t_k - t_{k-1} [s]; negative when the time goes back
};

struct TimestampCheck {
  double nominal_step_s = 0.0;  ///< 1 / nominal rate, else the median positive step; 0 = unknown
  std::size_t backwards = 0;    ///< steps < 0
  std::size_t jumps = 0;        ///< steps > kJumpSteps nominal steps
  std::optional<TimestampProblem> first;
};

/// nominal_rate_hz 0 = unknown (the median positive step is used).
TimestampCheck check_timestamps(const engine::ImuSeries& samples, double nominal_rate_hz);

/// 1-based line of data row `row` of a file read with `f`: rows are the non-blank lines after
/// the skipped lines and the header (datasets/formats/csv_format.cpp's read_csv); 0 if there is none.
std::size_t line_of_row(std::string_view text, const CsvFormat& f, std::size_t row);

/// Applies the policy to a recording read from `text` with `f`: nothing when the timestamps are
/// fine; strict: InputError(file, line, problem) at the first problem; otherwise the same text
/// as a warning (with the count of further problems) returned for the caller to print.
std::optional<std::string> timestamp_warning(const Recording& r, std::string_view text, const CsvFormat& f,
                                             bool strict);

}  // namespace pdr::datasets
