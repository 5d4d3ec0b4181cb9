#include "engine/stance/paper_detector.hpp"

#include <catch2/catch.hpp>

using namespace pdr::engine;

namespace {
std::vector<std::uint8_t> bits(const std::string& s) {
  std::vector<std::uint8_t> v;
  for (char c : s) v.push_back(c == '1');
  return v;
}
std::string str(const std::vector<std::uint8_t>& v) {
  std::string s;
  for (auto b : v) s += b ? '1' : '0';
  return s;
}
}  // namespace

TEST_CASE("round4 rounds half to even like numpy.around", "[engine][stance]") {
  // Expected values are numpy.around(x, 4) (numpy 1.24): x * 1e4 lands exactly on .5 for these.
  CHECK(round4(0.59995) == 0.6);       // 5999.5 -> 6000
  CHECK(round4(0.00005) == 0.0);       // 0.5 -> 0
  CHECK(round4(0.00125) == 0.0012);    // 12.5 -> 12
  CHECK(round4(-0.00025) == -0.0002);  // -2.5 -> -2
  CHECK(round4(0.00015) == 0.0001);    // 1.4999999999999998 -> 1
}

TEST_CASE("window pass 1 fills gaps shorter than W between stance samples", "[engine][stance]") {
  auto s = bits("1000100000");
  window_filter(s, 5);  // k=0: s[0] and s[4] -> fill 0..4; pass 2: k=5: s[5],s[9] false -> clear 5..9
  CHECK(str(s) == "1111100000");
}

TEST_CASE("window passes write in place, so a later k sees an earlier write", "[engine][stance]") {
  // Pass 1 with W=4: k=0 (s0, s3) fills 0..3; then k=2 sees s2 (written just now) and s5 and
  // fills 2..5. A filter reading the original array would leave s4 = 0 ("1111010").
  auto s = bits("1001010");
  window_filter(s, 4);
  CHECK(str(s) == "1111110");
  // Pass 2 clears short stance blips between motion: k=0 (s0,s2 false) clears the lone 1.
  auto t = bits("0100000");
  window_filter(t, 3);
  CHECK(str(t) == "0000000");
}

TEST_CASE("window filter leaves arrays shorter than W unchanged", "[engine][stance]") {
  auto s = bits("101");
  window_filter(s, 10);
  CHECK(str(s) == "101");
}

TEST_CASE("raw stance needs low rate and specific force between 9 and 11", "[engine][stance]") {
  ImuSeries imu(5);
  imu[0].b_f = Vec3(0, 0, 9.81);
  imu[1].b_f = Vec3(0, 0, 9.81);
  imu[1].b_omega = Vec3(0.6, 0, 0);  // not below the threshold
  imu[2].b_f = Vec3(0, 0, 11.0);     // not below 11
  imu[3].b_f = Vec3(0, 0, 9.00004);  // rounds to 9.0000: not above 9
  imu[4].b_f = Vec3(0, 0, 9.0001);
  const auto r = raw_stance(imu, kDefaultStanceDetector);
  CHECK(str(r) == "10001");
}
