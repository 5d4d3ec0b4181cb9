#include "engine/iez_filter.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "datasets/loader.hpp"
#include "engine/metrics.hpp"
#include "engine/registry.hpp"
#include "support/shared_data.hpp"
#include "support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {
// The authors' 9IEZ on the three reference recordings (reference_9iez.json, produced by their
// published Python): positions every 100th sample, final position, EP, ED, heading.
struct Reference {
  std::string name;
  nlohmann::json r;
  pdr::datasets::Recording rec;
};

std::vector<Reference> reference_recordings() {
  std::ifstream in(pdr::test::shared_file("spec/reference_9iez.json"));
  const auto ref = nlohmann::json::parse(in);
  std::vector<Reference> out;
  for (const auto& [name, r] : ref["recordings"].items()) {
    pdr::datasets::LoadOptions o;
    o.imu = r["imu"].get<int>();
    out.push_back({name, r,
                   pdr::datasets::load_recording(pdr::test::shared_file("datasets/iez/" + r["file"].get<std::string>()), o)});
  }
  REQUIRE(out.size() == 3);
  return out;
}

// Largest distance [m] between a trajectory and the reference's every-100th-sample positions.
double worst_against_reference(const RunResult& out, const nlohmann::json& r) {
  const auto& traj = r["traj_every_100"];
  double worst = 0.0;
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const Vec3 ref_pos(traj[i][0].get<double>(), traj[i][1].get<double>(), traj[i][2].get<double>());
    worst = std::max(worst, (out.n_pos[i * 100] - ref_pos).norm());
  }
  return worst;
}

// Agreement with the authors' code: 9IEZ matched it to 1.7e-13 m when written (issue 19); 1e-9 m
// leaves room for compiler and libm differences and is 1e6 times below any modelling change.
constexpr double kReferenceTolerance = 1e-9;  // m
}  // namespace

TEST_CASE("9IEZ reproduces the authors' implementation on the three reference recordings",
          "[engine][iez][shared]") {
  for (const auto& [name, r, rec] : reference_recordings()) {
    INFO(name);
    REQUIRE(rec.samples.size() == r["n"].get<std::size_t>());
    const auto out = make_algorithm("9IEZ")->run(rec.samples);
    REQUIRE(out.ok());
    CHECK(out.diag.stance_samples == r["stationary_count"].get<std::size_t>());
    CHECK(worst_against_reference(out, r) < kReferenceTolerance);
    const auto m = compute_metrics(out.n_pos, 22.1);
    CHECK(std::abs(m.EP - r["EP"].get<double>()) < kReferenceTolerance / 22.1);  // EP = |end| / D_T
    CHECK(std::abs(m.ED - r["ED"].get<double>()) < kReferenceTolerance / 22.1);  // ED = (D_T - D_E) / D_T
    CHECK(std::abs(m.D_E - r["dist_2d"].get<double>()) < kReferenceTolerance);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(m.final_position[c] - r["final_pos"][static_cast<std::size_t>(c)].get<double>()) <
            kReferenceTolerance);
    CHECK(std::atan2(out.C_nb_final(1, 0), out.C_nb_final(0, 0)) ==
          Approx(r["heading_final"].get<double>()).margin(1e-12));  // rad
  }
}

// The two equivalences of algorithms.md: 15 states with frozen biases are 9IEZ, and Madgwick with
// beta = 0 and the EKF's corrections fed back integrates the gyro as eq. (5) does. Both are
// checked against the authors' 9IEZ itself, on real walks with turns, so that a frame or
// ordering slip in either path shows.
TEST_CASE("15 states with frozen biases reproduce the authors' 9IEZ", "[engine][iez][shared]") {
  IezSettings s = kDefaultIez;
  s.prior_gyro_bias = s.prior_accel_bias = 0.0;
  s.sigma_gyro_bias_rw = s.sigma_accel_bias_rw = 0.0;
  for (const auto& [name, r, rec] : reference_recordings()) {
    INFO(name);
    const auto out = run_iez(rec.samples, s, 15, Orientation::kIntegration);
    REQUIRE(out.ok());
    CHECK(worst_against_reference(out, r) < kReferenceTolerance);
  }
}

TEST_CASE("Madgwick with beta = 0 and feedback reproduces the authors' 9IEZ", "[engine][iez][shared]") {
  IezSettings s = kDefaultIez;
  s.madgwick.beta = 0.0;
  s.madgwick.feedback = true;  // the EKF corrections reach the quaternion, as eq. (17) reaches C
  for (const auto& [name, r, rec] : reference_recordings()) {
    INFO(name);
    const auto out = run_iez(rec.samples, s, 9, Orientation::kMadgwick);
    REQUIRE(out.ok());
    CHECK(worst_against_reference(out, r) < kReferenceTolerance);
  }
}

namespace {
double yaw(const Mat3& C) { return std::atan2(C(1, 0), C(0, 0)); }
}  // namespace

TEST_CASE("15IEZ+ZARU estimates an injected gyro and accelerometer bias; its heading drifts less than 9IEZ's",
          "[engine][iez][physics]") {
  pdr::test::WalkSpec spec;
  spec.strides = 12;
  spec.b_gyro_bias = Vec3(0, 0, 0.5 * kPi / 180.0);  // 0.5 deg/s on z
  spec.b_accel_bias = Vec3(0, 0, 0.05);              // m/s^2
  spec.noise_accel = 0.02;
  spec.noise_gyro = 0.0017;
  const auto imu = pdr::test::make_straight_walk(spec);
  // The constant bias must be found by the filter, not by the static alignment.
  IezSettings s = kDefaultIez;
  s.alignment.gyro_bias_from_rest = false;
  s.prior_gyro_bias = 1.0 * kPi / 180.0;  // rad/s: a prior that admits the injected bias
  s.prior_accel_bias = 0.1;               // m/s^2
  s.sigma_zaru = 0.01;                    // rad/s
  const auto r9 = run_iez(imu, s, 9, Orientation::kIntegration);
  const auto r15 = run_iez(imu, s, 15, Orientation::kIntegration);
  REQUIRE(r9.ok());
  REQUIRE(r15.ok());
  const Vec3 bg = r15.diag.b_gyro.back(), ba = r15.diag.b_accel.back();
  CHECK(std::abs(bg.z() - spec.b_gyro_bias.z()) < 0.2 * spec.b_gyro_bias.z());
  CHECK(std::abs(ba.z() - spec.b_accel_bias.z()) < 0.5 * spec.b_accel_bias.z());
  // The true heading stays 0 for the whole walk.
  CHECK(std::abs(yaw(r15.C_nb_final)) < 0.5 * std::abs(yaw(r9.C_nb_final)));
  CHECK(std::abs(yaw(r9.C_nb_final)) > 0.1);  // ~0.5 deg/s over ~22 s: 9IEZ cannot see it
}

TEST_CASE("too few samples and a foot never at rest are reported as failures", "[engine][iez]") {
  ImuSeries short_imu(150);
  for (auto& m : short_imu) m.b_f = Vec3(0, 0, 9.81);
  const auto r = run_iez(short_imu, kDefaultIez, 9, Orientation::kIntegration);
  CHECK_FALSE(r.ok());
  CHECK_THAT(r.diag.failure, Catch::Contains("too few samples"));

  ImuSeries moving(500);
  for (auto& m : moving) m.b_f = Vec3(0, 0, 15.0);  // never inside 9..11 m/s^2
  const auto r2 = run_iez(moving, kDefaultIez, 15, Orientation::kIntegration);
  CHECK_FALSE(r2.ok());
  CHECK_THAT(r2.diag.failure, Catch::Contains("no zero-velocity update"));
}
