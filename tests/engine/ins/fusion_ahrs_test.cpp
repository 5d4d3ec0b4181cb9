// Stage A of x-io's Gait-Tracking (engine/ins/fusion_ahrs.hpp) against docs/methods/xio-gait-tracking.md: the
// library's constants bit for bit, the offset's counter semantics, and the AHRS outputs the spec
// lists for the short walk (s13), compared exactly (they are floats written in full).
#include "engine/ins/fusion_ahrs.hpp"

#include <bit>
#include <catch2/catch.hpp>

#include "support/xio_walk.hpp"

using namespace pdr::engine;

TEST_CASE("Fusion's fast inverse square root is the 6c0de47 bit trick, not 1/sqrt", "[engine][fusion_ahrs]") {
  CHECK(fusion_inv_sqrt(1.0f) == 1.0001187324523926f);  // s5.6: FISR(1) = 1.00011873
  for (float m : {0.25f, 1.0f, 2.0f, 97.5f}) {
    const float exact = 1.0f / std::sqrt(m);
    CHECK(std::abs(fusion_inv_sqrt(m) - exact) < 1e-3f * exact);  // "up to a few 1e-4" relative (s5.6)
    CHECK(fusion_inv_sqrt(m) != exact);
  }
}

TEST_CASE("gyro offset: coefficient bits, quiet-sample counter, output before the update", "[engine][fusion_ahrs]") {
  FusionOffset off(400);
  CHECK(std::bit_cast<std::uint32_t>(off.k) == 0x39A4B5BEu);  // s4 table
  CHECK(off.timeout == 2000u);
  const Vec3f quiet{1.0f, -3.0f, 0.5f};  // |u| = 3 is quiet: the test is strict (> 3)
  for (int i = 0; i < 2000; ++i) REQUIRE(off.update(quiet) == quiet);
  CHECK(off.b == Vec3f{0.0f, 0.0f, 0.0f});  // b moves only on the 2001st quiet sample
  CHECK(off.update(quiet) == quiet);        // that sample's output uses the old offset
  CHECK(off.b == Vec3f{1.0f * off.k, -3.0f * off.k, 0.5f * off.k});
  const Vec3f b = off.b;
  CHECK(off.update({0.0f, 3.5f, 0.0f})[1] == 3.5f - b[1]);  // loud: the counter restarts
  CHECK(off.counter == 0u);
  for (int i = 0; i < 2000; ++i) off.update(quiet);
  CHECK(off.b == b);
}

TEST_CASE("AHRS on the short walk: q and Earth acceleration at samples 0, 1, 1192 (s13)",
          "[engine][fusion_ahrs][shared]") {
  const auto in = pdr::test::read_xio_input("short");
  const auto dt = pdr::test::xio_steps(in);
  std::vector<float> dtf(dt.size());
  for (std::size_t i = 0; i < dt.size(); ++i) dtf[i] = static_cast<float>(dt[i]);
  const auto run = run_fusion(in.gyro_dps, in.accel_g, dtf, 400);
  REQUIRE(run.q.size() == 16539);
  struct Row {
    std::size_t i;
    double w, x, y, z, ax, ay, az;
  };
  const Row rows[] = {
      {0, 1.0001187324523926, 0, 0, 0, -4.846296310424805, 2.375572443008423, -1.65185546875},
      {1, 0.9999149441719055, 0.00897231325507164, 0.01850968413054943, -0.00016612799663562328, -4.52017879486084,
       2.1854753494262695, -1.4193198680877686},
      {1192, 0.9585651755332947, 0.1351851522922516, 0.2487771362066269, -0.0350835882127285, -0.015943311154842377,
       0.05951530113816261, -0.009913370013237},
  };
  for (const auto& r : rows) {
    INFO("sample " << r.i);
    const auto& q = run.q[r.i];
    CHECK(double(q.w) == r.w);
    CHECK(double(q.x) == r.x);
    CHECK(double(q.y) == r.y);
    CHECK(double(q.z) == r.z);
    const auto& a = run.n_acc_mps2[r.i];
    CHECK(double(a[0]) == r.ax);
    CHECK(double(a[1]) == r.ay);
    CHECK(double(a[2]) == r.az);
  }
  CHECK(run.initialising_samples == 1192);  // samples 0-1191; rejection starts at 1192
  CHECK(run.max_rejection_timer == 317u);   // recovery (r > 2000) never triggers
}
