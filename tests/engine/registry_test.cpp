// The shared battery: every registered algorithm must pass these.
#include "engine/registry.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "datasets/sim/foot_motion.hpp"
#include "datasets/sim/simulated_dataset.hpp"
#include "engine/metrics/walk_metrics.hpp"
#include "engine/stance/stance.hpp"
#include "support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {
/// Each algorithm set to the fixtures' 100 Hz step and 9.81 m/s^2 gravity (PYSHOE's own
/// defaults are PyShoe's 200 Hz and 9.8029 m/s^2).
std::unique_ptr<Algorithm> for_fixtures(AlgorithmFactory make) {
  auto a = make();
  a->set_parameter("dt", 0.01);
  a->set_parameter("gravity", pdr::test::kG);
  return a;
}
}  // namespace

#ifdef PDR_BATTERY_FACTORY
// test_algorithm_template compiles this file with docs/adding-an-algorithm.md's template, which
// is not registered: the battery runs on it alone, as on a newly added algorithm.
namespace pdr::engine {
std::unique_ptr<Algorithm> PDR_BATTERY_FACTORY();
}
#endif

namespace {
/// What the battery runs on: every registered algorithm (or the template, see above).
std::vector<AlgorithmFactory> battery_factories() {
#ifdef PDR_BATTERY_FACTORY
  return {&PDR_BATTERY_FACTORY};
#else
  return {algorithm_factories().begin(), algorithm_factories().end()};
#endif
}
/// Names the algorithm and where to look in every failure it causes.
std::string failing(const Algorithm& a) {
  return "algorithm " + a.id() +
         " (the file under engine/algorithms/ defining its factory) fails the shared battery "
         "of tests/engine/registry_test.cpp";
}
void for_each_algorithm(const std::function<void(const Algorithm&)>& f) {
  for (auto make : battery_factories()) {
    const auto a = for_fixtures(make);
    INFO(failing(*a));
    f(*a);
  }
}
}  // namespace

TEST_CASE("registry ids are unique and resolvable", "[engine][registry]") {
  std::set<std::string> ids;
  for (auto make : algorithm_factories()) {
    const auto a = make();
    INFO("algorithm " << a->id() << " (engine/registry.cpp lists its factory)");
    CHECK(ids.insert(a->id()).second);
    CHECK_FALSE(a->description().empty());
    REQUIRE(make_algorithm(a->id()));
    CHECK(make_algorithm(a->id())->id() == a->id());
  }
  CHECK(ids.count("9IEZ"));
  CHECK(ids.count("9IEZ+MAD"));
  CHECK(ids.count("15IEZ+ZARU"));
  CHECK(ids.count("15IEZ+ZARU+MAD"));
  CHECK_FALSE(make_algorithm("no-such-algorithm"));
}

namespace {
/// The straight walk with the real walks' noise per sample (accelerometer 0.03 m/s^2, gyro
/// 0.0017 rad/s; docs/methods/simulator.md s1).
ImuSeries noisy_straight_walk() {
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.03;
  spec.noise_gyro = 0.0017;
  return pdr::test::make_straight_walk(spec);
}
}  // namespace

/// Samples at the start that an algorithm may spend settling at rest. Only XIO has any, by
/// construction: x-io's AHRS starts level while the foot is tilted, so its first Earth
/// accelerations exceed the moving threshold, and x-io's method never corrects a run that is
/// moving at sample 0 (docs/methods/xio-gait-tracking.md s8, s10); its margin echo follows within 2 margins.
std::size_t settling_samples(const Algorithm& a, const RunResult& r) {
  if (a.id() != "XIO") return 0;
  std::size_t k = 0;
  for (std::size_t i = 0; i < r.diag.stance.size(); ++i)
    if (!r.diag.stance[i]) k = i + 1;
  return k;
}

TEST_CASE("battery: a foot at rest stays put", "[engine][battery]") {
  const auto imu = pdr::test::make_rest(20.0, 0.4, 0.03, 0.0017);
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    REQUIRE(r.ok());
    const std::size_t settle = settling_samples(a, r);
    CHECK(settle <= 20);  // XIO: 0.2 s at 100 Hz, 2 margins of int(0.1 fs)
    // GAITMAP's detector uses full windows only: up to one window step (7 samples at 100 Hz)
    // after the last full window is never at rest (gaitmap's behaviour).
    const std::size_t tail = a.id() == "GAITMAP" ? 7 : 0;
    CHECK(r.diag.stance_samples + tail >= imu.size() - settle);  // all at rest after settling
    double worst = 0.0;
    for (std::size_t k = settle; k < r.n_pos.size(); ++k)
      worst = std::max(worst, (r.n_pos[k] - r.n_pos[settle]).norm());
    // GAITMAP never aligns to gravity and its error model has no half-acceleration term, so a
    // tilted foot at rest drifts by 0.5 g sin(tilt) / fs per second (docs/methods/gaitmap-rts.md
    // "Inputs and frames"): 0.38 m over these 20 s at 0.4 rad; held to that rate, 5 % above.
    const double drift = 0.5 * pdr::test::kG * std::sin(0.4) / 100.0 * 20.0 * 1.05;  // m
    CHECK(worst < (a.id() == "GAITMAP" ? drift : 1e-3));                             // m, over 20 s of noisy rest
    CHECK(r.n_pos[settle].norm() < 5e-3);  // m, XIO's start-up drift (9 mm on x-io's 400 Hz short walk, s13)
    // The fixture has no sensor bias: an estimated accelerometer bias stays near that truth.
    // 0.02 m/s^2 (2 mg) is 7x what the 15-state filters estimate here and a fifth of what a
    // gravity constant off by 1 % (9.7 or 9.9 m/s^2) pushes into it (0.09-0.11 m/s^2).
    if (!r.diag.b_accel.empty()) CHECK(r.diag.b_accel.back().norm() < 0.02);  // m/s^2
  });
}

TEST_CASE("battery: outputs are finite and runs are deterministic", "[engine][battery]") {
  const auto imu = noisy_straight_walk();
  for_each_algorithm([&](const Algorithm& a) {
    const auto r1 = a.run(imu);
    const auto r2 = a.clone()->run(imu);
    REQUIRE(r1.ok());
    REQUIRE(r1.n_pos.size() == imu.size());
    for (const auto& p : r1.n_pos) REQUIRE(p.allFinite());
    for (double tr : r1.diag.P_trace) REQUIRE(std::isfinite(tr));
    CHECK(r1.diag.updates > 0);
    for (std::size_t k = 0; k < r1.n_pos.size(); ++k) REQUIRE(r1.n_pos[k] == r2.n_pos[k]);
  });
}

TEST_CASE("battery: a short straight walk comes out straight and of the right length", "[engine][battery]") {
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.03;
  spec.noise_gyro = 0.0017;
  const auto imu = pdr::test::make_straight_walk(spec);
  const double length = spec.strides * spec.stride_m;  // 9.6 m along +x
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    REQUIRE(r.ok());
    const Vec3 end = r.n_pos.back();
    CHECK(end.x() == Approx(length).epsilon(0.03));
    CHECK(std::abs(end.y()) < 0.02 * length);
    CHECK(std::abs(end.z()) < 0.05);
    const auto m = compute_metrics(r.n_pos, length);
    CHECK(std::abs(*m.ED) < 0.03);
  });
}

namespace {
/// Share of the walking time (first to last non-stance sample) the detector marks as stance.
double stance_fraction_of_walking(const std::vector<std::uint8_t>& stance) {
  std::size_t first = 0, last = stance.size();
  while (first < stance.size() && stance[first]) ++first;
  while (last > first && stance[last - 1]) --last;
  if (last <= first) return 0.0;
  std::size_t n = 0;
  for (std::size_t k = first; k < last; ++k) n += stance[k] != 0;
  return static_cast<double>(n) / static_cast<double>(last - first);
}
}  // namespace

TEST_CASE("battery: simulated walks with turns, stance roll and sensor errors", "[engine][battery]") {
  // Four walks of the embedded simulator (seed 19, C33, IMU 1): three 90 deg turns, the foot's
  // slow roll in stance, turn-on gyro bias and drift, noise, scale and cross-axis errors, within
  // the real walks' ranges (docs/methods/simulator.md s1). Bounds from there: on the real walks the
  // detector marks 0.314-0.336 of the walking time as stance (widened to 0.29-0.37 for four
  // walks: the simulated ones give 0.315-0.344), and the acceptance asks abs(ED) below about 0.1
  // on unclipped configurations (correct code: 0.03-0.07 on average, ZVR included). A halved
  // detector threshold drops the stance share to about 0.17; a ZUPT trusted 300 times less
  // (sigma 3 m/s) gives mean abs(ED) 0.27-0.83.
  pdr::datasets::sim::SimulationRequest request;
  request.seed = 19;
  std::vector<pdr::datasets::Recording> walks;
  for (int i = 1; i <= 4; ++i)
    walks.push_back(pdr::datasets::sim::to_recording(pdr::datasets::sim::simulate_walk(request, i), 1, request.config));
  for_each_algorithm([&](const Algorithm& given) {
    // GAITMAP's detector default (2310129700) is set for gaitmap's own sensor and marks 0.13 of
    // the simulated walking as stance; the battery holds its filter to the common bounds with
    // the stance found (threshold 1e10, docs/methods/gaitmap-rts.md).
    const auto configured = given.clone();
    if (given.id() == "GAITMAP") REQUIRE(configured->set_parameter("stance.threshold", 1e10));
    const Algorithm& a = *configured;
    double stance = 0.0, abs_ed = 0.0;
    for (const auto& w : walks) {
      const auto r = a.run(w.samples);
      REQUIRE(r.ok());
      stance += stance_fraction_of_walking(r.diag.stance) / 4.0;
      abs_ed += std::abs(*compute_metrics(r.n_pos, w.true_length_m).ED) / 4.0;
    }
    INFO(a.id() << ": stance share " << stance << ", mean abs(ED) " << abs_ed);
    CHECK(stance > 0.29);
    CHECK(stance < 0.37);
    // The simulator's acceptance (docs/methods/simulator.md s5) is stated for the paper's
    // filters. The peers' methods run with
    // their publishers' settings for other sensors and are held to bounds of their own, 0.05
    // above what they give here: XIO 0.385 (on the 20 unclipped real walks 0.037-0.092, a
    // simulator gap; 0.25 without the heel-strike ring), PYSHOE
    // 0.401 (PyShoe's MicroStrain noise and SHOE threshold on an MPU-6050; 0.31 before).
    // GAITMAP (at threshold 1e10, above): 0.129; no alignment to gravity and an open-loop filter
    // (docs/methods/gaitmap-rts.md).
    const double bound = a.id() == "XIO"                  ? 0.435
                         : a.id().rfind("PYSHOE", 0) == 0 ? 0.451
                         : a.id() == "GAITMAP"            ? 0.179
                                                          : 0.1;  // and PYSHOE+RTS
    CHECK(abs_ed < bound);
  });
}

namespace {
/// Rotation angle of C_a C_b^T [rad]: how far apart two attitudes are.
double angle_between(const Mat3& C_a, const Mat3& C_b) {
  return std::acos(std::clamp(((C_a * C_b.transpose()).trace() - 1.0) / 2.0, -1.0, 1.0));
}
/// Heading change from C_a to C_b about `n_up` [rad], right-handed: the angle by which
/// C_b C_a^T turns a horizontal direction, measured in the plane normal to n_up (the vertical
/// in the algorithm's own frame: GAITMAP's z is the sensor's tilted z at the start).
double heading_change(const Mat3& C_a, const Mat3& C_b, const Vec3& n_up) {
  const Vec3 u = n_up.normalized();
  const Vec3 h = u.unitOrthogonal();
  const Vec3 turned = C_b * C_a.transpose() * h;
  return std::atan2(u.dot(h.cross(turned)), h.dot(turned));
}
/// Samples an algorithm's attitude needs at rest before it holds: XIO's AHRS starts at the
/// identity and tilts to gravity with its ramped gain over its 3 s initialisation
/// (docs/methods/xio-gait-tracking.md s5); every other algorithm starts aligned (GAITMAP at its
/// own start, the sensor frame).
std::size_t attitude_settling_samples(const Algorithm& a) { return a.id() == "XIO" ? 300 : 0; }
}  // namespace

TEST_CASE("battery: one attitude per sample, a rotation, the last the final one", "[engine][battery]") {
  const auto imu = noisy_straight_walk();
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    REQUIRE(r.ok());
    REQUIRE(r.diag.C_nb.size() == r.n_pos.size());
    double worst_orthogonality = 0.0, worst_det = 0.0;
    for (const auto& C : r.diag.C_nb) {
      worst_orthogonality = std::max(worst_orthogonality, (C.transpose() * C - Mat3::Identity()).cwiseAbs().maxCoeff());
      worst_det = std::max(worst_det, std::abs(C.determinant() - 1.0));
    }
    // A rotation to rounding: each attitude is a Cayley/Pade rotation or a normalised quaternion's
    // matrix, so C^T C = I within a few 1e-16 per step; 1e-9 leaves room for rounding accumulated
    // over a walk's thousands of steps and catches any non-rotation (a sum, an unnormalised q).
    CHECK(worst_orthogonality < 1e-9);
    CHECK(worst_det < 1e-9);
  });
}

TEST_CASE("battery: a foot at rest keeps its attitude, levelled by gravity", "[engine][battery]") {
  // The rest fixture of "a foot at rest stays put": pitched 0.4 rad, accelerometer noise 0.03
  // m/s^2 and gyro noise 0.0017 rad/s per sample, no bias. n_f = C_nb f_b must point up: the
  // aligned roll and pitch (alignment.hpp) are off by the noise of the mean of the alignment
  // window, about 0.03 / 9.81 / sqrt(200) = 2e-4 rad; the filters hold them there. ZVR only
  // integrates the gyro with the bias of the same window's mean, off by 0.0017 / sqrt(200) =
  // 1.2e-4 rad/s per axis: 2.4e-3 rad per axis over the 20 s, 4.2e-3 rad as a 3-axis angle
  // (1 sigma; the rate noise itself adds 7.6e-4). Bound 0.015 rad, 3.5 sigma of that (ZVR gives
  // 5.1e-3). A transposed C_nb tilts the foot by 2 x 0.4 rad.
  const auto imu = pdr::test::make_rest(20.0, 0.4, 0.03, 0.0017);
  Vec3 b_f_mean = Vec3::Zero();
  for (const auto& m : imu) b_f_mean += m.b_f / static_cast<double>(imu.size());
  const Vec3 b_up = b_f_mean.normalized();
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    REQUIRE(r.ok());
    REQUIRE(r.diag.C_nb.size() == imu.size());
    const std::size_t settle = attitude_settling_samples(a);
    double worst_tilt = 0.0, worst_turn = 0.0;
    for (std::size_t k = settle; k < imu.size(); ++k) {
      worst_tilt = std::max(worst_tilt, std::acos(std::clamp((r.diag.C_nb[k] * b_up).z(), -1.0, 1.0)));
      worst_turn = std::max(worst_turn, angle_between(r.diag.C_nb[k], r.diag.C_nb[settle]));
    }
    INFO("tilt from gravity " << worst_tilt << " rad, attitude change " << worst_turn << " rad");
    CHECK(worst_turn < 0.015);  // rad, as the tilt: nothing turns a foot at rest
    // GAITMAP never aligns to gravity: its attitude starts at the sensor frame and stays there
    // (docs/methods/gaitmap-rts.md "Inputs and frames"), so the foot's 0.4 rad pitch remains.
    if (a.id() == "GAITMAP")
      CHECK(worst_tilt == Approx(0.4).margin(0.015));
    else
      CHECK(worst_tilt < 0.015);  // rad
  });
}

/// Whether an algorithm takes the gyro's turn-on bias out before it walks (the IEZ filters and
/// ZVR: the mean rate of the alignment window, alignment.hpp). PyShoe and gaitmap do not, and
/// x-io's AHRS offset estimate moves only while still, slowly (docs/methods/xio-gait-tracking.md).
bool removes_turn_on_bias(const Algorithm& a) {
  const auto id = a.id();
  return id != "XIO" && id != "GAITMAP" && id.rfind("PYSHOE", 0) != 0;
}

TEST_CASE("battery: the heading change over a simulated walk is the true one", "[engine][battery]") {
  // The simulated walks of the test above: three clockwise corners, a heading change foot-flat
  // to foot-flat of -272 to -279 deg (the truth's first and last foot headings). Both ends are at
  // rest with the foot flat, so the sensor's attitude differs only by that turn about the
  // vertical. The error budget: the gyro's scale-factor tolerance, 3 % read as 3 sigma
  // (docs/methods/simulator.md s2), times the turn: 0.14 rad (the algorithms that remove the
  // turn-on bias give 0.004-0.069 rad); plus, for those that leave the turn-on bias in, the drawn
  // bias's norm times the walk's duration (they give 0.03-0.28 rad). A transposed attitude turns
  // the other way (an error of 3.3 rad); a gyro read 10 % off, 0.48 rad.
  pdr::datasets::sim::SimulationRequest request;
  request.seed = 19;
  for_each_algorithm([&](const Algorithm& given) {
    const auto configured = given.clone();
    if (given.id() == "GAITMAP") REQUIRE(configured->set_parameter("stance.threshold", 1e10));  // as above
    const Algorithm& a = *configured;
    for (int i = 1; i <= 4; ++i) {
      const auto walk = pdr::datasets::sim::simulate_walk(request, i);
      const auto rec = pdr::datasets::sim::to_recording(walk, 1, request.config);
      const auto r = a.run(rec.samples);
      REQUIRE(r.ok());
      REQUIRE(r.diag.C_nb.size() == rec.samples.size());
      const auto& strides = walk.path.strides;
      const double truth = strides.back().yaw_to - strides.front().yaw_from;  // rad
      const std::size_t k0 = attitude_settling_samples(a);
      Vec3 b_f = Vec3::Zero();  // the vertical in the body frame: the first second of standing
      for (std::size_t k = 0; k < 100; ++k) b_f += rec.samples[k].b_f;
      const Vec3 n_up = r.diag.C_nb[k0] * b_f.normalized();
      const double est = heading_change(r.diag.C_nb[k0], r.diag.C_nb.back(), n_up);
      const double err = std::remainder(est - truth, 2.0 * 3.141592653589793);
      double bound = 0.03 * std::abs(truth);  // rad
      if (!removes_turn_on_bias(a))
        bound += walk.errors[0].gyro_bias.norm() * (rec.samples.back().t_s - rec.samples[k0].t_s);
      INFO("walk " << i << ": true heading change " << truth << " rad, estimated " << est << ", error " << err
                   << ", bound " << bound);
      CHECK(std::abs(err) < bound);
    }
  });
}

TEST_CASE("a smoother's attitude is nearer the truth than its forward filter's", "[engine][battery]") {
  // Every registered "X+RTS" against "X" on the simulated walks: the true attitude is the foot's
  // pose times the sensor's mounting (C_nb = C_nf C_fb, datasets/sim/foot_motion.hpp), compared by
  // tilt (the body's vertical, free of the yaw each frame starts with). With every measurement
  // behind it the smoothed tilt is the better one: its RMS error is 0.61-0.79 of the filter's here
  // (0.021-0.065 rad against 0.032-0.098); bound 0.85. The smoothed error applied with the
  // wrong sign makes it worse than the filter's.
  pdr::datasets::sim::SimulationRequest request;
  request.seed = 19;
  for (auto make : battery_factories()) {
    const auto smoother = for_fixtures(make);
    const std::string id = smoother->id();
    if (id.size() < 4 || id.compare(id.size() - 4, 4, "+RTS") != 0) continue;
    const auto filter = make_algorithm(id.substr(0, id.size() - 4));
    if (!filter) continue;
    filter->set_parameter("dt", 0.01);
    filter->set_parameter("gravity", pdr::test::kG);
    INFO(failing(*smoother));
    for (int i = 1; i <= 4; ++i) {
      const auto walk = pdr::datasets::sim::simulate_walk(request, i);
      const auto rec = pdr::datasets::sim::to_recording(walk, 1, request.config);
      const auto rs = smoother->run(rec.samples), rf = filter->run(rec.samples);
      REQUIRE(rs.ok());
      REQUIRE(rf.ok());
      double ms_s = 0.0, ms_f = 0.0;
      for (std::size_t k = 0; k < rec.samples.size(); ++k) {
        const Mat3 C_true = pdr::datasets::sim::evaluate(walk.path, walk.truth.t_s[k]).C_nf * walk.errors[0].C_fb;
        const Vec3 b_up = C_true.transpose() * Vec3::UnitZ();
        const auto tilt = [&](const Mat3& C) { return std::acos(std::clamp((C * b_up).z(), -1.0, 1.0)); };
        ms_s += std::pow(tilt(rs.diag.C_nb[k]), 2) / static_cast<double>(rec.samples.size());
        ms_f += std::pow(tilt(rf.diag.C_nb[k]), 2) / static_cast<double>(rec.samples.size());
      }
      INFO("walk " << i << ": RMS tilt error smoothed " << std::sqrt(ms_s) << " rad, forward " << std::sqrt(ms_f));
      CHECK(std::sqrt(ms_s) < 0.85 * std::sqrt(ms_f));
    }
  }
}

/// x-io's method is defined by its own moving detection (Earth acceleration with margins,
/// docs/methods/xio-gait-tracking.md s8), which the stance component does not replace.
bool has_stance_component(const Algorithm& a) { return a.id() != "XIO"; }

TEST_CASE("battery: every algorithm with every stance detector walks straight", "[engine][battery]") {
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.03;
  spec.noise_gyro = 0.0017;
  const auto imu = pdr::test::make_straight_walk(spec);
  const auto truth = pdr::test::straight_walk_truth(spec);
  REQUIRE(truth.n_pos.size() == imu.size());
  const StanceLabelSet labels{{"walk_rest", truth.at_rest}};
  RunInput in(imu);
  in.labels = &labels;
  in.truth_pos = &truth.n_pos;
  const double length = spec.strides * spec.stride_m;
  // Settings between this walk's rest and swing statistics (measured on it). ARED, W = 5: rest
  // p99 1.9e-5, swing p5 0.2 rad^2/s^2 (the pure-pitch swing turns at zero rate mid-swing).
  // AMVD and MBGTD need W = 15 (0.15 s at 100 Hz): over 5 samples the smooth sinusoidal swing
  // acceleration looks constant; then AMVD rest p50 0.0027 / swing p5 0.34 m^2/s^4, MBGTD
  // 0.65 / 9.0 m/s^2. Without a setting: the detector's default (tuned on PyShoe's data).
  const std::map<std::string, std::pair<double, int>> tuned{
      {"ared", {0.02, 5}}, {"amvd", {0.03, 15}}, {"mbgtd", {3.0, 15}}};
  for (auto make : battery_factories())
    for (const char* det : kStanceDetectorNames) {
      auto a = for_fixtures(make);
      if (!has_stance_component(*a)) continue;
      INFO(failing(*a) << ", detector " << det);
      REQUIRE(a->set_text_parameter("stance.detector", det));
      if (tuned.count(det)) {
        REQUIRE(a->set_parameter("stance.threshold", tuned.at(det).first));
        REQUIRE(a->set_parameter("stance.lrt_window", tuned.at(det).second));
      }
      REQUIRE(a->set_text_parameter("stance.labels", "walk_rest"));
      const auto r = a->run(in);
      REQUIRE(r.ok());
      REQUIRE(r.n_pos.size() == imu.size());
      CHECK(r.diag.stance_samples > imu.size() / 3);
      CHECK(r.n_pos.back().x() == Approx(length).epsilon(0.03));
      CHECK(std::abs(r.n_pos.back().y()) < 0.02 * length);
      // labels that do not exist, or truth the recording lacks, fail the run with a reason
      if (std::string(det) == "labels") {
        REQUIRE(a->set_text_parameter("stance.labels", "zv_nope"));
        const auto bad = a->run(in);
        CHECK_THAT(bad.diag.failure, Catch::Matchers::Contains("no stance labels 'zv_nope' (it has: walk_rest)"));
      }
      if (std::string(det) == "vicon")
        CHECK_THAT(a->run(imu).diag.failure, Catch::Matchers::Contains("needs a truth position"));
    }
}

TEST_CASE("battery: absurd finite readings fail the run instead of returning non-finite positions",
          "[engine][battery]") {
  auto imu = pdr::test::make_rest(5.0, 0.0, 0.0, 0.0);
  for (std::size_t k = 250; k < imu.size(); ++k)
    imu[k].b_f.x() = 1e308;  // m/s^2, finite: the velocity overflows (libFuzzer, MAT path)
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    if (!r.ok()) return;
    for (const auto& p : r.n_pos) REQUIRE(p.allFinite());
  });
}

TEST_CASE("every algorithm takes the stance component's parameters", "[engine][registry][battery]") {
  for (auto make : battery_factories()) {
    auto a = make();
    if (!has_stance_component(*a)) continue;
    INFO(failing(*a));
    bool detector = false, threshold = false;
    for (const auto& p : a->parameters()) {
      if (p.key == "stance.detector")
        detector = p.type == ParameterType::kChoice && p.choices.size() == kStanceDetectorNames.size();
      if (p.key == "stance.threshold") threshold = p.from_recording;
    }
    CHECK(detector);
    CHECK(threshold);
    CHECK_FALSE(a->set_text_parameter("stance.detector", "no-such-detector"));
    CHECK_FALSE(a->set_text_parameter("stance.gyro_threshold", "shoe"));  // a number, not a text
  }
}

TEST_CASE("parameters are listed with units and can be set by key", "[engine][registry]") {
  auto a = make_algorithm("15IEZ+ZARU");
  REQUIRE(a);
  bool found = false;
  for (const auto& p : a->parameters())
    if (p.key == "madgwick.beta") found = true;
  CHECK(found);
  CHECK(a->set_parameter("stance.gyro_threshold", 0.3));
  for (const auto& p : a->parameters())
    if (p.key == "stance.gyro_threshold") CHECK(p.value_si == 0.3);
  CHECK_FALSE(a->set_parameter("stance.no_such_key", 1.0));
}
