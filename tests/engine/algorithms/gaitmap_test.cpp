// The registered GAITMAP algorithm against gaitmap's own output on its example walk (left foot,
// ShoeZuptDetector at the example's best threshold): positions, ZUPT counts and regions, and the
// exact solution of the same equations (80-bit evaluation) that a sound implementation meets.
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "datasets/formats/loader.hpp"
#include "engine/stance/gaitmap_detector.hpp"
#include "engine/registry.hpp"
#include "tests/support/shared_data.hpp"
#include "tests/support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {

constexpr double kBestThreshold = 2782559402.2071257;  // numpy logspace(5, 10, 10)[8], gaitmap's example

nlohmann::json reference() {
  std::ifstream in(pdr::test::shared_file("spec/reference_gaitmap.json"));
  return nlohmann::json::parse(in);
}

ImuSeries example_foot(int imu) {
  pdr::datasets::LoadOptions o;
  o.format = pdr::datasets::FileFormat::kGaitmap;
  o.imu = imu;
  return pdr::datasets::load_recording(pdr::test::shared_file("datasets/gaitmap/imu_sample.csv"), o).samples;
}

RunResult run_gaitmap(const ImuSeries& imu, double threshold) {
  auto a = make_algorithm("GAITMAP");
  REQUIRE(a);
  REQUIRE(a->set_parameter("dt", 1.0 / 204.8));
  if (threshold > 0.0) REQUIRE(a->set_parameter("stance.threshold", threshold));
  auto r = a->run(imu);
  REQUIRE(r.ok());
  return r;
}

/// gaitmap's position_ row k (k = 0 .. N, except 1): n_pos[0] is row 0, n_pos[k - 1] row k >= 2.
Vec3 position_row(const RunResult& r, std::size_t k) {
  REQUIRE(k != 1);
  return k == 0 ? r.n_pos[0] : r.n_pos[k - 1];
}

double max_row_error(const RunResult& r, const nlohmann::json& rows, const nlohmann::json& positions) {
  double worst = 0.0;
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const auto& p = positions[j];
    worst =
        std::max(worst, (position_row(r, rows[j].get<std::size_t>()) - Vec3(p[0], p[1], p[2])).cwiseAbs().maxCoeff());
  }
  return worst;
}

std::size_t regions(const std::vector<std::uint8_t>& zupt) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < zupt.size(); ++i) n += zupt[i] && (i == 0 || !zupt[i - 1]);
  return n;
}

}  // namespace

TEST_CASE("GAITMAP lands on the exact solution of gaitmap's equations on its example walk",
          "[engine][gaitmap][shared]") {
  const auto ref = reference();
  const auto imu = example_foot(1);
  REQUIRE(imu.size() == ref["N"].get<std::size_t>());
  const auto r = run_gaitmap(imu, kBestThreshold);
  REQUIRE(r.n_pos.size() == imu.size());
  CHECK(r.n_pos[0] == Vec3::Zero());  // gaitmap's row 0: the position error of state 0 has no variance
  // The exact (80-bit) evaluation: S inverted by LU lands 6.8e-12 m from it; gaitmap's own SVD
  // pseudo-inverse of S (condition ~1e13) lands 1.0e-6 m away, which 1e-9 m tells apart.
  const auto& ext = ref["extended_precision"];
  CHECK(max_row_error(r, ref["position_rows"], ext["position_every_20"]) < 1e-9);
  const auto& fe = ext["final_position"];
  CHECK((r.n_pos.back() - Vec3(fe[0], fe[1], fe[2])).cwiseAbs().maxCoeff() < 1e-9);
  // gaitmap's own positions: apart by its rounding (1.0e-6 m on this walk, the reference's
  // max_abs_diff_gaitmap_vs_extended_m), and by no more.
  const double gaitmap_rounding = ext["max_abs_diff_gaitmap_vs_extended_m"].get<double>();
  CHECK(max_row_error(r, ref["position_rows"], ref["position_every_20"]) < gaitmap_rounding + 1e-9);
  const auto& f = ref["final_position"];
  CHECK((r.n_pos.back() - Vec3(f[0], f[1], f[2])).cwiseAbs().maxCoeff() < gaitmap_rounding + 1e-9);
}

TEST_CASE("GAITMAP's ZUPTs are gaitmap's: counts, regions and the unused tail", "[engine][gaitmap][shared]") {
  const auto ref = reference();
  const auto r = run_gaitmap(example_foot(1), kBestThreshold);
  CHECK(r.diag.stance_samples == ref["n_zupt_samples"].get<std::size_t>());   // 2433
  CHECK(r.diag.updates == r.diag.stance_samples);                             // one 4-row update per ZUPT sample
  CHECK(regions(r.diag.stance) == ref["n_zupt_regions"].get<std::size_t>());  // 33
  // The first region covers samples 0 .. 180 (end exclusive 181).
  const std::size_t first_end = ref["first_zupt_region"][1].get<std::size_t>();
  for (std::size_t i = 0; i < first_end; ++i) REQUIRE(r.diag.stance[i] == 1);
  CHECK(r.diag.stance[first_end] == 0);
  // Only full windows count: the last 7 samples (7921 .. 7927) are never ZUPTs, 7920 is.
  CHECK(r.diag.stance[7920] == 1);
  for (std::size_t i = 7921; i < r.diag.stance.size(); ++i) CHECK(r.diag.stance[i] == 0);
}

TEST_CASE("GAITMAP's ZUPT counts at the detector's default and the grid's highest threshold, both feet",
          "[engine][gaitmap][shared]") {
  // gaitmap's counts on its example (docs/methods/gaitmap-rts.md "The example's score").
  CHECK(run_gaitmap(example_foot(1), 0.0).diag.stance_samples == 2358);  // default 2310129700
  CHECK(run_gaitmap(example_foot(2), 0.0).diag.stance_samples == 2476);
  CHECK(run_gaitmap(example_foot(2), kBestThreshold).diag.stance_samples == 2673);
  CHECK(run_gaitmap(example_foot(1), 1e10).diag.stance_samples == 3064);
  CHECK(run_gaitmap(example_foot(2), 1e10).diag.stance_samples == 3048);
}

TEST_CASE("gaitmap's window rounding: half to even, as Python's round", "[engine][gaitmap]") {
  const auto w204 = gaitmap_window(kDefaultGaitmapZupt, 1.0 / 204.8);
  CHECK(w204.length == 31);   // 30.72
  CHECK(w204.overlap == 16);  // 15.5 rounds to even 16, not 15
  const auto w200 = gaitmap_window(kDefaultGaitmapZupt, 1.0 / 200.0);
  CHECK(w200.length == 30);
  CHECK(w200.overlap == 15);
}

TEST_CASE("GAITMAP's trajectory turns with the sensor's mounting yaw", "[engine][gaitmap][shared]") {
  // The output frame is the sensor frame at sample 0, so a sensor mounted turned about its z axis
  // gives the same trajectory turned by the same angle; the detector sees only norms and the
  // mean gravity direction. What is left is input rounding, far below the millimetre.
  const auto imu = example_foot(1);
  const Mat3 C = Eigen::AngleAxisd(0.7, Vec3::UnitZ()).toRotationMatrix();
  ImuSeries turned = imu;
  for (auto& m : turned) {
    m.b_f = C * m.b_f;
    m.b_omega = C * m.b_omega;
  }
  const auto a = run_gaitmap(imu, kBestThreshold), b = run_gaitmap(turned, kBestThreshold);
  REQUIRE(a.diag.stance == b.diag.stance);
  double worst = 0.0;
  for (std::size_t k = 0; k < a.n_pos.size(); ++k) worst = std::max(worst, (C * a.n_pos[k] - b.n_pos[k]).norm());
  CHECK(worst < 1e-9);
}

TEST_CASE("GAITMAP turns a z-down IMU 180 degrees about x, as gaitmap's callers do", "[engine][gaitmap][shared]") {
  const auto imu = example_foot(1);
  ImuSeries down = imu;
  for (auto& m : down) {
    m.b_f = Vec3(m.b_f.x(), -m.b_f.y(), -m.b_f.z());
    m.b_omega = Vec3(m.b_omega.x(), -m.b_omega.y(), -m.b_omega.z());
  }
  const auto a = run_gaitmap(imu, kBestThreshold), b = run_gaitmap(down, kBestThreshold);
  for (std::size_t k = 0; k < a.n_pos.size(); ++k) REQUIRE(a.n_pos[k] == b.n_pos[k]);  // negation is exact
}

TEST_CASE("GAITMAP at rest: a level foot stays at the origin, a tilted one at height 0", "[engine][gaitmap]") {
  // 100 Hz: windows of 15 samples every 7 (overlap 7.5 rounds to 8); the samples after the last
  // full window are never ZUPTs.
  auto a = make_algorithm("GAITMAP");
  REQUIRE(a->set_parameter("dt", 0.01));
  const auto level = pdr::test::make_rest(5.0, 0.0, 0.0, 0.0);
  const auto r = a->run(level);
  REQUIRE(r.ok());
  CHECK(r.diag.stance_samples == (level.size() - 15) / 7 * 7 + 15);
  double worst = 0.0;
  for (const auto& p : r.n_pos) worst = std::max(worst, p.norm());
  CHECK(worst == 0.0);  // gravity removed exactly, nothing to integrate
  // No gravity alignment: a 0.3 rad tilt is never estimated (docs/methods/gaitmap-rts.md "Inputs
  // and frames"); the level-walking measurement still holds the height within 2.3 mm over 5 s
  // (the horizontal residual gravity drifts x by 1.45 cm/s, gaitmap's behaviour).
  const auto tilted = a->run(pdr::test::make_rest(5.0, 0.3, 0.0, 0.0));
  REQUIRE(tilted.ok());
  double height = 0.0;
  for (const auto& p : tilted.n_pos) height = std::max(height, std::abs(p.z()));
  CHECK(height < 2.5e-3);
}
