// libFuzzer target: the prototype's CSV, read both ways (datasets/formats/iez_csv.hpp rows of counts and
// the loader's iez_format); the two must agree, and every algorithm runs on what parses.
#include <cstdint>
#include <string>

#include "datasets/formats/csv_format.hpp"
#include "datasets/formats/iez_csv.hpp"
#include "datasets/input_error.hpp"
#include "experiments/fuzz/fuzz_support.hpp"

using namespace pdr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.csv";
  const engine::RangeConfig config{static_cast<int>(size % 4), static_cast<int>(size / 4 % 4)};
  std::optional<datasets::Recording> rows_way, format_way;
  try {
    rows_way = datasets::to_recording(datasets::parse_iez_csv(text, name), 2, config, name);
  } catch (const datasets::InputError&) {}
  try {
    format_way = datasets::read_csv(text, name, datasets::iez_format(2), config);
  } catch (const datasets::InputError&) {}
  if (rows_way && format_way) {
    if (rows_way->samples.size() != format_way->samples.size()) fuzz::finding("iez readers disagree on the rows");
    for (std::size_t k = 0; k < rows_way->samples.size(); ++k)
      if (rows_way->samples[k].b_f != format_way->samples[k].b_f ||
          rows_way->samples[k].b_omega != format_way->samples[k].b_omega)
        fuzz::finding("iez readers disagree on a value");
    if (rows_way->clipped.gyro_samples != format_way->clipped.gyro_samples ||
        rows_way->clipped.accel_samples != format_way->clipped.accel_samples)
      fuzz::finding("iez readers disagree on clipping");
  }
  if (format_way) fuzz::run_all_algorithms(format_way->samples);
  return 0;
}
