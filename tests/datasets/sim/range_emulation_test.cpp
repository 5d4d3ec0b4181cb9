#include "datasets/sim/range_emulation.hpp"

#include <catch2/catch.hpp>

using namespace pdr::datasets;
using namespace pdr::datasets::sim;

TEST_CASE("range emulation clips at the narrower limits and requantises", "[sim]") {
  IezRow row;
  row.counts = {1000, -4097, 32767, 100, -3000, 20, 2048, 0, -32768, 16, 4000, -1};
  const auto out = emulate_ranges(std::vector<IezRow>{row}, {3, 3}, {0, 0});
  const auto& c = out.front().counts;
  CHECK(c[0] == 8000);    // 1000 * 16384 / 2048
  CHECK(c[1] == -32768);  // -4097 * 8 clips
  CHECK(c[2] == 32767);   // saturated stays saturated
  CHECK(c[3] == 799);     // round(100 * 131 / 16.4) = round(798.78)
  CHECK(c[4] == -23963);  // -3000 * 131 / 16.4 = -23963.4, inside the range
  CHECK(c[8] == -32768);
  CHECK(c[11] == -8);
  CHECK_THROWS_AS(emulate_ranges(std::vector<IezRow>{row}, {0, 0}, {3, 3}), std::invalid_argument);
  CHECK(can_emulate({3, 3}, {3, 0}));
  CHECK_FALSE(can_emulate({0, 3}, {3, 3}));
}
