// libFuzzer target: the generic column-mapping reader (datasets/formats/csv_format.hpp) with the SI and
// x-io layouts and with format detection; every algorithm runs on what parses, with the
// recorded timestamps and with the fixed step.
#include <cstdint>
#include <string>

#include "datasets/formats/csv_format.hpp"
#include "datasets/input_error.hpp"
#include "experiments/fuzz/fuzz_support.hpp"

using namespace pdr;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string name = "fuzz.csv";
  for (const auto& format : {datasets::si_format(), datasets::xio_format(), datasets::detect_format(text, 1)}) {
    try {
      const auto r = datasets::read_csv(text, name, format, engine::RangeConfig{3, 3});
      const bool timestamps = size % 2 == 1;
      fuzz::run_all_algorithms(r.samples, {{"time.use_timestamps", timestamps ? 1.0 : 0.0}, {"dt", 0.01}});
    } catch (const datasets::InputError&) {}
  }
  return 0;
}
