// The shared battery: every registered algorithm must pass these.
#include "engine/registry.hpp"

#include <catch2/catch.hpp>
#include <map>
#include <set>

#include "engine/metrics.hpp"
#include "engine/stance.hpp"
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
void for_each_algorithm(const std::function<void(const Algorithm&)>& f) {
  for (auto make : algorithm_factories()) {
    const auto a = for_fixtures(make);
    INFO("algorithm " << a->id());
    f(*a);
  }
}
}  // namespace

TEST_CASE("registry ids are unique and resolvable", "[engine][registry]") {
  std::set<std::string> ids;
  for (auto make : algorithm_factories()) {
    const auto a = make();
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

TEST_CASE("battery: a foot at rest stays put", "[engine][battery]") {
  const auto imu = pdr::test::make_rest(20.0, 0.4, 0.03, 0.0017);
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    REQUIRE(r.ok());
    CHECK(r.diag.stance_samples == imu.size());
    double worst = 0.0;
    for (const auto& p : r.n_pos) worst = std::max(worst, p.norm());
    CHECK(worst < 1e-3);  // m, over 20 s of noisy rest
  });
}

TEST_CASE("battery: outputs are finite and runs are deterministic", "[engine][battery]") {
  pdr::test::WalkSpec spec;
  spec.noise_accel = 0.03;
  spec.noise_gyro = 0.0017;
  const auto imu = pdr::test::make_straight_walk(spec);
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
    CHECK(std::abs(m.ED) < 0.03);
  });
}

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
  const std::map<std::string, std::pair<double, int>> tuned{{"ared", {0.02, 5}}, {"amvd", {0.03, 15}}, {"mbgtd", {3.0, 15}}};
  for (auto make : algorithm_factories())
    for (const char* det : kStanceDetectorNames) {
      auto a = for_fixtures(make);
      INFO("algorithm " << a->id() << ", detector " << det);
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
      if (std::string(det) == "vicon") CHECK_THAT(a->run(imu).diag.failure, Catch::Matchers::Contains("needs a truth position"));
    }
}

TEST_CASE("battery: absurd finite readings fail the run instead of returning non-finite positions", "[engine][battery]") {
  auto imu = pdr::test::make_rest(5.0, 0.0, 0.0, 0.0);
  for (std::size_t k = 250; k < imu.size(); ++k) imu[k].b_f.x() = 1e308;  // m/s^2, finite: the velocity overflows (libFuzzer, MAT path)
  for_each_algorithm([&](const Algorithm& a) {
    const auto r = a.run(imu);
    if (!r.ok()) return;
    for (const auto& p : r.n_pos) REQUIRE(p.allFinite());
  });
}

TEST_CASE("every algorithm takes the stance component's parameters", "[engine][registry]") {
  for (auto make : algorithm_factories()) {
    auto a = make();
    INFO("algorithm " << a->id());
    bool detector = false, threshold = false;
    for (const auto& p : a->parameters()) {
      if (p.key == "stance.detector") detector = p.type == ParameterType::kChoice && p.choices.size() == kStanceDetectorNames.size();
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
