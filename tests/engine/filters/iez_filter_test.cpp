#include "engine/filters/iez_filter.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "datasets/formats/loader.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "engine/registry.hpp"
#include "support/shared_data.hpp"
#include "support/synthetic_walk.hpp"
#include "support/truth_errors.hpp"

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
    out.push_back(
        {name, r,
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

// Agreement with the authors' code: 9IEZ matched it to 1.7e-13 m when written; 1e-9 m
// leaves room for compiler and libm differences and is 1e6 times below any modelling change.
constexpr double kReferenceTolerance = 1e-9;  // m
}  // namespace

TEST_CASE("9IEZ reproduces the authors' implementation on the three reference recordings", "[engine][iez][shared]") {
  for (const auto& [name, r, rec] : reference_recordings()) {
    INFO(name);
    REQUIRE(rec.samples.size() == r["n"].get<std::size_t>());
    const auto out = make_algorithm("9IEZ")->run(rec.samples);
    REQUIRE(out.ok());
    CHECK(out.diag.stance_samples == r["stationary_count"].get<std::size_t>());
    CHECK(worst_against_reference(out, r) < kReferenceTolerance);
    const auto m = compute_metrics(out.n_pos, 22.1);
    CHECK(std::abs((*m.EP) - r["EP"].get<double>()) < kReferenceTolerance / 22.1);  // EP = |end| / D_T
    CHECK(std::abs((*m.ED) - r["ED"].get<double>()) < kReferenceTolerance / 22.1);  // ED = (D_T - D_E) / D_T
    CHECK(std::abs(m.D_E - r["dist_2d"].get<double>()) < kReferenceTolerance);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(m.final_position[c] - r["final_pos"][static_cast<std::size_t>(c)].get<double>()) <
            kReferenceTolerance);
    CHECK(std::atan2(out.C_nb_final()(1, 0), out.C_nb_final()(0, 0)) ==
          Approx(r["heading_final"].get<double>()).margin(1e-12));  // rad
  }
}

// The two equivalences (docs/methods/iez-filters.md s6, docs/methods/madgwick.md s3): 15 states
// with frozen biases are 9IEZ, and Madgwick with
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

TEST_CASE("15IEZ+ZARU estimates an injected gyro and accelerometer bias, its heading drifts less than 9IEZ's",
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
  CHECK(std::abs(yaw(r15.C_nb_final())) < 0.5 * std::abs(yaw(r9.C_nb_final())));
  CHECK(std::abs(yaw(r9.C_nb_final())) > 0.1);  // ~0.5 deg/s over ~22 s: 9IEZ cannot see it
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

TEST_CASE("RTS smoothing on simulated walks: closer to the truth than the filter, velocity ~0 at stance, same end",
          "[engine][iez][rts]") {
  pdr::datasets::sim::SimulationRequest req;  // C33, seed 1: the paper sweep's walks
  for (const std::string id : {"9IEZ", "15IEZ+ZARU"}) {
    INFO(id);
    auto filter = make_algorithm(id);
    auto smoother = make_algorithm(id);
    REQUIRE(smoother->set_parameter("smoother.rts", 1.0));
    const auto c = pdr::test::compare_on_walks(*filter, *smoother, req, 4);
    REQUIRE(c.all_ok);
    CHECK(c.same_end);
    INFO(c.describe());
    const auto& sum = c.mean;
    // The whole-walk error is the heading drift's, which the smoother does not observe: it moves
    // it by a few mm either way (measured 185.7 -> 189.9 mm for 9IEZ, 196.6 -> 195.6 mm for
    // 15IEZ+ZARU; the heel-strike ring's velocity error arrives at the end of the swing, where
    // the smoother's random-walk model spreads it back over the whole swing).
    CHECK(std::abs(sum[1].horizontal - sum[0].horizontal) < 0.1 * sum[0].horizontal);
    CHECK(sum[1].swing < sum[0].swing);  // measured 31.5 vs 61.6 mm (9IEZ), 30.8 vs 59.1 mm (15IEZ+ZARU)
    // The first stance samples still carry the ring's aliased velocity, which the smoother can
    // only split between them: on the unclipped real walks (9IEZ + RTS) the worst stance |v| is
    // 0.052-0.086 m/s (12 of 14 walks; 0.32-0.35 on the C33 file), measured here 0.081, 0.080.
    CHECK(c.worst_stance_speed_smoothed < 0.1);  // m/s
    CHECK(c.worst_stance_speed_smoothed < c.worst_stance_speed_filtered);
  }
}

TEST_CASE(
    "RTS smoothing over a dropped sample: a repeated timestamp leaves the smoothed walk of the recording without it",
    "[engine][iez][rts]") {
  // A dropped sample is a step with F = I, no noise and no update (time_step.hpp): the filter
  // carries its state over and the smoother's adjoint passes through it unchanged, so the
  // smoothed positions are those without the copy, bit for bit, the copy repeating its original.
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.02;
  spec.noise_gyro = 0.0017;
  const auto imu = pdr::test::make_straight_walk(spec);  // 100 Hz
  constexpr std::size_t kCopied = 780;                   // t = 7.8 s, the middle of the fourth swing
  auto with_copy = imu;
  with_copy.insert(with_copy.begin() + static_cast<std::ptrdiff_t>(kCopied) + 1, imu[kCopied]);
  IezSettings s = kDefaultIez;
  s.time.use_timestamps = true;  // the copy's step is 0: dropped (time.bad_step_policy = drop)
  s.smoother_rts = true;
  for (const int states : {9, 15}) {
    INFO(states << " states");
    const auto plain = run_iez(imu, s, states, Orientation::kIntegration);
    const auto copied = run_iez(with_copy, s, states, Orientation::kIntegration);
    REQUIRE(plain.ok());
    REQUIRE(copied.ok());
    REQUIRE(copied.n_pos.size() == plain.n_pos.size() + 1);
    for (std::size_t k = 0; k < plain.n_pos.size(); ++k) {
      const std::size_t j = k <= kCopied ? k : k + 1;
      INFO("sample " << k);
      REQUIRE(copied.n_pos[j] == plain.n_pos[k]);
    }
    CHECK(copied.n_pos[kCopied + 1] == copied.n_pos[kCopied]);
    // And the smoother does move this walk: positions before the copy differ from the filter's.
    IezSettings filtered = s;
    filtered.smoother_rts = false;
    const auto f = run_iez(imu, filtered, states, Orientation::kIntegration);
    REQUIRE(f.ok());
    CHECK((f.n_pos[kCopied] - plain.n_pos[kCopied]).norm() > 1e-3);  // m
  }
}

TEST_CASE("level floor on simulated flat-floor walks: the final height error shrinks, the horizontal one does not grow",
          "[engine][iez][floor]") {
  pdr::datasets::sim::SimulationRequest req;  // the course is flat and the loop closes: truth end = start
  for (const std::string id : {"9IEZ", "15IEZ+ZARU"}) {
    INFO(id);
    auto plain = make_algorithm(id);
    auto floor = make_algorithm(id);
    REQUIRE(floor->set_parameter("floor.level", 1.0));
    auto smoothed = floor->clone();
    REQUIRE(smoothed->set_parameter("smoother.rts", 1.0));
    double height_plain = 0.0, height_floor = 0.0, horizontal_plain = 0.0, horizontal_floor = 0.0;
    double worst_stance_height = 0.0;  // smoothed, relative to the first stance
    for (int i = 1; i <= 4; ++i) {
      const auto walk = pdr::datasets::sim::simulate_walk(req, i);
      const auto rec = pdr::datasets::sim::to_recording(walk, 2, req.config);
      const auto a = plain->run(rec.samples);
      const auto b = floor->run(rec.samples);
      REQUIRE(a.ok());
      REQUIRE(b.ok());
      height_plain += std::abs(a.n_pos.back().z()) / 4.0;
      height_floor += std::abs(b.n_pos.back().z()) / 4.0;
      horizontal_plain += a.n_pos.back().head<2>().norm() / 4.0;
      horizontal_floor += b.n_pos.back().head<2>().norm() / 4.0;
      const auto c = smoothed->run(rec.samples);  // the replay must include the floor updates
      REQUIRE(c.ok());
      double first = std::numeric_limits<double>::quiet_NaN();
      for (std::size_t k = 0; k < c.n_pos.size(); ++k)
        if (c.diag.stance[k]) {
          if (std::isnan(first)) first = c.n_pos[k].z();
          worst_stance_height = std::max(worst_stance_height, std::abs(c.n_pos[k].z() - first));
        }
    }
    INFO("mean final height error " << height_plain << " -> " << height_floor << " m; horizontal " << horizontal_plain
                                    << " -> " << horizontal_floor << " m");
    CHECK(height_floor < 0.005);  // m, half floor.sigma; measured 0.4 and 0.9 mm (from 231 and 312 mm)
    CHECK(height_floor < 0.05 * height_plain);
    CHECK(horizontal_floor < 1.05 * horizontal_plain);  // measured 94.2 vs 94.8 mm, 97.9 vs 98.7 mm
    // m: the unclipped real walks (floor.level + RTS, flat floor) give 4-20 mm; measured here
    // 17.9 and 17.6 mm (the heel-strike ring's aliased vertical velocity at each footfall).
    CHECK(worst_stance_height < 0.02);
  }
}

TEST_CASE(
    "injected faults: a velocity bias drifts the position by b t, a step error equals a longer dt, "
    "an alignment shortfall a shorter window",
    "[engine][iez][fault]") {
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.02;
  spec.noise_gyro = 0.0017;
  const auto imu = pdr::test::make_straight_walk(spec);  // 100 Hz, dt = 0.01 s
  const auto run = [&](const IezSettings& s, int states) { return run_iez(imu, s, states, Orientation::kIntegration); };
  for (const int states : {9, 15}) {
    INFO(states << " states");
    const auto plain = run(kDefaultIez, states);
    REQUIRE(plain.ok());
    // Nothing reads the position back (no level floor): the bias adds b dt to x at every one of
    // the n - 1 steps and changes nothing else. 1e-9 m: rounding of ~1e3 additions of ~1e-5 m.
    IezSettings biased = kDefaultIez;
    biased.fault.velocity_bias = 0.001;  // m/s
    const auto b = run(biased, states);
    REQUIRE(b.ok());
    const double t_end = static_cast<double>(imu.size() - 1) * kDefaultIez.dt;
    const Vec3 shift = b.n_pos.back() - plain.n_pos.back();
    CHECK(shift.x() == Approx(0.001 * t_end).margin(1e-9));
    CHECK(std::abs(shift.y()) < 1e-9);
    CHECK(std::abs(shift.z()) < 1e-9);
    // Every step 1 % long is the step 0.0101 s: the same filter up to the rounding of 0.01 x 1.01.
    IezSettings stepped = kDefaultIez, longer = kDefaultIez;
    stepped.fault.step_error = 0.01;
    longer.dt = 0.0101;  // s
    const auto st = run(stepped, states), lo = run(longer, states);
    REQUIRE(st.ok());
    CHECK((st.n_pos.back() - lo.n_pos.back()).norm() < 1e-9);
    CHECK((st.n_pos.back() - plain.n_pos.back()).norm() > 1e-3);  // and it does move the walk
    // 1 s shorter than the 200-sample (2 s) window is the 100-sample window, bit for bit.
    IezSettings shortened = kDefaultIez, hundred = kDefaultIez;
    shortened.fault.alignment_shortfall = 1.0;  // s
    hundred.alignment.samples = 100;
    const auto sh = run(shortened, states), hu = run(hundred, states);
    REQUIRE(sh.ok());
    CHECK(sh.n_pos.back() == hu.n_pos.back());
    shortened.fault.alignment_shortfall = 2.0;  // s: nothing left
    const auto none = run(shortened, states);
    CHECK_FALSE(none.ok());
    CHECK_THAT(none.diag.failure, Catch::Contains("fault.alignment_shortfall leaves no alignment window"));
  }
}
