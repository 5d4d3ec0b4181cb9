#include "datasets/formats/timestamps.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"

namespace pdr::datasets {

namespace {
std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g s", s);
  return buf;
}
}  // namespace

TimestampCheck check_timestamps(const engine::ImuSeries& samples, double nominal_rate_hz) {
  TimestampCheck c;
  if (samples.size() < 2) return c;
  if (nominal_rate_hz > 0.0) {
    c.nominal_step_s = 1.0 / nominal_rate_hz;
  } else {
    std::vector<double> steps;
    for (std::size_t k = 1; k < samples.size(); ++k)
      if (const double d = samples[k].t_s - samples[k - 1].t_s; d > 0.0) steps.push_back(d);
    if (!steps.empty()) {
      const auto mid = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
      std::nth_element(steps.begin(), mid, steps.end());
      c.nominal_step_s = *mid;
    }
  }
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double d = samples[k].t_s - samples[k - 1].t_s;
    const bool back = d < 0.0;
    const bool jump = c.nominal_step_s > 0.0 && d > kJumpSteps * c.nominal_step_s;
    c.backwards += back;
    c.jumps += jump;
    if ((back || jump) && !c.first) c.first = TimestampProblem{k, d};
  }
  return c;
}

std::size_t line_of_row(std::string_view text, const CsvFormat& f, std::size_t row) {
  const std::size_t skip = f.skip_lines + (f.header ? 1 : 0);
  std::size_t seen = 0, found = 0;
  for_each_line(text, [&](std::size_t line, std::string_view) {
    if (found == 0 && seen++ == skip + row) found = line;
  });
  return found;
}

std::optional<std::string> timestamp_warning(const Recording& r, std::string_view text, const CsvFormat& f,
                                             bool strict) {
  const auto c = check_timestamps(r.samples, f.nominal_rate_hz);
  if (!c.first) return std::nullopt;
  const auto& p = *c.first;
  const double from = r.samples[p.sample - 1].t_s, to = r.samples[p.sample].t_s;
  std::string problem =
      p.step_s < 0.0 ? "timestamp goes back by " + seconds(-p.step_s)
                     : "timestamp jumps by " + seconds(p.step_s) + " (nominal step " + seconds(c.nominal_step_s) + ")";
  problem += ", from " + seconds(from) + " to " + seconds(to);
  const std::size_t line = line_of_row(text, f, p.sample);
  if (strict) throw InputError(r.source, line, problem);
  const std::size_t more = c.backwards + c.jumps - 1;
  if (more > 0)
    problem += "; " + std::to_string(more) + " more such step" + (more > 1 ? "s" : "") + " (in all " +
               std::to_string(c.backwards) + " back, " + std::to_string(c.jumps) +
               (c.jumps == 1 ? " jump)" : " jumps)");
  return InputError(r.source, line, problem).what();
}

}  // namespace pdr::datasets
