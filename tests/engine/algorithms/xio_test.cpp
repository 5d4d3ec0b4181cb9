// The registered XIO algorithm: it sees what x-io's script sees although pdrbench's loader
// converts the walks to SI (every row kept; float(SI / factor) == float(parsed decimal) on every
// sample), so its trajectory is the reference method's bit for bit.
#include <catch2/catch.hpp>

#include "datasets/formats/loader.hpp"
#include "engine/ins/mpu6050.hpp"
#include "engine/registry.hpp"
#include "support/xio_walk.hpp"

using namespace pdr::engine;

namespace {
pdr::datasets::Recording load_xio(const std::string& walk) {
  pdr::datasets::LoadOptions o;
  o.format = pdr::datasets::FileFormat::kXio;
  return pdr::datasets::load_recording(pdr::test::xio_walk_path(walk), o);
}
}  // namespace

TEST_CASE("the loader's SI values of the x-io walks convert back to the script's floats", "[engine][xio][shared]") {
  for (const std::string walk : {"short", "long"}) {
    INFO(walk << " walk");
    const auto rows = pdr::test::read_xio_rows(walk);
    const auto rec = load_xio(walk);
    REQUIRE(rec.samples.size() == rows.size());  // every row, duplicates included (s2)
    std::size_t differ = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& s = rec.samples[i];
      differ += s.t_s != rows[i][0];
      for (Eigen::Index k = 0; k < 3; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        differ += static_cast<float>(s.b_omega[k] / kRadPerDeg) != static_cast<float>(rows[i][1 + kk]);
        differ += static_cast<float>(s.b_f[k] / kReferenceGravity) != static_cast<float>(rows[i][4 + kk]);
      }
    }
    CHECK(differ == 0);
  }
}

TEST_CASE("XIO from the registry reproduces the method on the loaded walks", "[engine][xio][shared]") {
  for (const std::string walk : {"short", "long"}) {
    INFO(walk << " walk");
    auto a = make_algorithm("XIO");
    REQUIRE(a);
    REQUIRE(a->set_parameter("dt", 0.0025));  // the x-io format's nominal 400 Hz
    const auto r = a->run(load_xio(walk).samples);
    REQUIRE(r.ok());
    const auto in = pdr::test::read_xio_input(walk);
    const auto tr = xio_gait_tracking(in, pdr::test::xio_steps(in), 400);
    REQUIRE(r.n_pos.size() == tr.n_pos.size());
    std::size_t differ = 0, still = 0;
    for (std::size_t i = 0; i < r.n_pos.size(); ++i) {
      differ += r.n_pos[i] != tr.n_pos[i];
      differ += r.diag.stance[i] != (tr.moving[i] ? 0 : 1);
      still += tr.moving[i] ? 0u : 1u;
    }
    CHECK(differ == 0);
    CHECK(r.diag.stance_samples == still);
    CHECK(r.diag.updates == tr.periods.size());
  }
}

TEST_CASE("XIO rejects a sample rate that leaves no margin", "[engine][xio]") {
  auto a = make_algorithm("XIO");
  REQUIRE(a->set_parameter("dt", 0.5));
  const auto r = a->run(ImuSeries(10));
  CHECK_FALSE(r.ok());
  CHECK_THAT(r.diag.failure, Catch::Contains("dt"));
}
