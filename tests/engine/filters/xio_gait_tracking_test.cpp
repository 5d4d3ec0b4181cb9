// Stage B of x-io's Gait-Tracking and the whole method (engine/filters/xio_gait_tracking.hpp) against
// docs/methods/xio-gait-tracking.md s8-s13 and reference_xio.json (positions to 1e-9 m, the spec's bound).
#include "engine/filters/xio_gait_tracking.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "support/xio_walk.hpp"

using namespace pdr::engine;

namespace {
std::vector<Vec3> acc_with_ones(std::size_t n, std::initializer_list<std::size_t> loud) {
  std::vector<Vec3> acc(n, Vec3(0.0, 0.0, 2.9));  // below the strict 3 m/s^2
  for (auto i : loud) acc[i] = Vec3(0.0, 0.0, 3.1);
  return acc;
}
std::vector<std::size_t> moving_samples(const std::vector<std::uint8_t>& m) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (m[i]) out.push_back(i);
  return out;
}
std::vector<std::size_t> sample_range(std::size_t a, std::size_t b) {  // a .. b inclusive
  std::vector<std::size_t> out;
  for (auto i = a; i <= b; ++i) out.push_back(i);
  return out;
}
}  // namespace

TEST_CASE("moving margins: pass 1 leads over i..i+M-1, pass 2 trails over i-M..i-1 (s8)", "[engine][xio]") {
  // One loud sample at 100, M = 10: moving on OR raw[i-10 .. i+8], i.e. 92 .. 110.
  CHECK(moving_samples(xio_moving(acc_with_ones(200, {100}), 10)) == sample_range(92, 110));
  // A start-up run at 0..2: pass 2 never visits i <= M, so 0..2 stay, 3..10 are still and an
  // echo run appears at 11..12 (the 41-64 echo of the x-io walks at M = 40).
  auto expect = sample_range(0, 2);
  expect.push_back(11);
  expect.push_back(12);
  CHECK(moving_samples(xio_moving(acc_with_ones(200, {0, 1, 2}), 10)) == expect);
  // A loud last sample: pass 1 keeps its raw value, pass 2 looks only before it and clears it.
  CHECK(moving_samples(xio_moving(acc_with_ones(30, {29}), 10)) == std::vector<std::size_t>{});
}

TEST_CASE("moving periods: last still sample to last moving sample, runs at either end are not periods (s10)",
          "[engine][xio]") {
  const std::vector<std::uint8_t> m{1, 1, 0, 0, 1, 1, 0, 0, 1, 1};
  CHECK(xio_moving_periods(m) == std::vector<MovingPeriod>{{3, 5}});
}

TEST_CASE("XIO on the short walk equals x-io's reference outputs", "[engine][xio][shared]") {
  const auto in = pdr::test::read_xio_input("short");
  const auto tr = xio_gait_tracking(in, pdr::test::xio_steps(in), 400);
  const auto ref = pdr::test::xio_reference();
  REQUIRE(tr.n_pos.size() == ref["n_samples"].get<std::size_t>());

  // s8: start-up run 0-24, still 25-40, echo 41-64.
  for (std::size_t i = 0; i <= 64; ++i) CHECK(tr.moving[i] == (i <= 24 || i >= 41 ? 1 : 0));
  // s10/s13: 17 periods, the echo first.
  REQUIRE(tr.periods.size() == 17);
  CHECK(tr.periods.front() == MovingPeriod{40, 64});
  CHECK(tr.periods.back() == MovingPeriod{13109, 13440});
  for (const auto& p : tr.periods) {  // s11: both ends exactly zero after drift removal
    CHECK(tr.n_vel[p.start] == Vec3::Zero());
    CHECK(tr.n_vel[p.stop] == Vec3::Zero());
  }
  // s13: the uncorrected start-up velocity and the position after the echo run.
  const Vec3 v24(-0.22670278349912665, 0.11211189600862095, -0.05667876483810269);
  const Vec3 p64(-0.008420483795064177, 0.004101601213430617, -0.0022809450500231986);
  CHECK(tr.n_vel[24] == v24);                 // m/s, bit for bit (the spec validates every velocity sample so)
  CHECK((tr.n_pos[64] - p64).norm() < 1e-9);  // m, the spec's bound

  const auto& idx = ref["sample_index"];
  const auto& pos = ref["position_m"];
  double worst = 0.0;
  for (std::size_t j = 0; j < idx.size(); ++j) {
    const Vec3 r(pos[j][0].get<double>(), pos[j][1].get<double>(), pos[j][2].get<double>());
    worst = std::max(worst, (tr.n_pos[idx[j].get<std::size_t>()] - r).norm());
  }
  CHECK(worst < 1e-9);  // m (docs/methods/xio-gait-tracking.md: reproduced to 1e-9 m)
  const auto& f = ref["final_position_m"];
  CHECK((tr.n_pos.back() - Vec3(f[0].get<double>(), f[1].get<double>(), f[2].get<double>())).norm() < 1e-9);
  CHECK(std::abs(tr.n_pos.back().norm() - ref["final_displacement_m"].get<double>()) < 1e-9);
}

TEST_CASE("XIO on the long walk prints x-io's published 421 mm", "[engine][xio][shared]") {
  const auto in = pdr::test::read_xio_input("long");
  REQUIRE(in.t_s.size() == 28132);
  const auto tr = xio_gait_tracking(in, pdr::test::xio_steps(in), 400);
  for (std::size_t i = 0; i <= 64; ++i) CHECK(tr.moving[i] == (i <= 24 || i >= 41 ? 1 : 0));  // s8, both walks
  CHECK(tr.moving.back() == 0);  // s10: the last run has a stop
  // The script prints the displacement to 3 decimals (s12); x-io's README gives 421 mm.
  CHECK(std::round(tr.n_pos.back().norm() * 1000.0) == 421.0);
}
