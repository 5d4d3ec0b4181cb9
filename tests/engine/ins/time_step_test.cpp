#include "engine/ins/time_step.hpp"

#include <catch2/catch.hpp>

#include "engine/filters/iez_filter.hpp"
#include "engine/registry.hpp"
#include "support/synthetic_walk.hpp"

using namespace pdr::engine;

namespace {
ImuSeries at_times(std::initializer_list<double> t) {
  ImuSeries s;
  for (double x : t) s.push_back(ImuSample{x, Vec3(0, 0, 9.81), Vec3::Zero()});
  return s;
}
TimeStepSettings with(int bad, int gap) {
  TimeStepSettings s;
  s.use_timestamps = true;
  s.bad_step_policy = bad;
  s.gap_policy = gap;
  return s;
}
}  // namespace

TEST_CASE("fixed step unless timestamps are used, report either way", "[engine][time_step]") {
  const auto imu = at_times({0.0, 0.01, 0.01, 0.03, 0.02, 0.09});
  const auto fixed = compute_time_steps(imu, 0.01, TimeStepSettings{});
  CHECK(fixed.dt == std::vector<double>{0.0, 0.01, 0.01, 0.01, 0.01, 0.01});
  CHECK(fixed.report.steps == 5);
  CHECK(fixed.report.zero_steps == 1);
  CHECK(fixed.report.negative_steps == 1);
  CHECK(fixed.report.gaps == 1);  // 0.06 s > 4 * 0.01 s
  CHECK(fixed.report.failure.empty());
  CHECK(fixed.report.mean_rate_hz == Approx(5 / 0.09));
}

TEST_CASE("zero and negative steps: drop, nominal or fail", "[engine][time_step]") {
  const auto imu = at_times({0.0, 0.01, 0.01, 0.03, 0.02, 0.04});
  const auto drop = compute_time_steps(imu, 0.01, with(kBadStepDrop, kGapIntegrate));
  // Dropped samples get dt = 0 and the next step counts from the last kept sample (0.03).
  REQUIRE(drop.dt.size() == 6);
  CHECK(drop.dt[1] == Approx(0.01));
  CHECK(drop.dt[2] == 0.0);
  CHECK(drop.dt[3] == Approx(0.02));
  CHECK(drop.dt[4] == 0.0);
  CHECK(drop.dt[5] == Approx(0.01));
  const auto nominal = compute_time_steps(imu, 0.01, with(kBadStepNominal, kGapIntegrate));
  CHECK(nominal.dt[2] == 0.01);
  CHECK(nominal.dt[4] == 0.01);
  CHECK(nominal.dt[5] == Approx(0.02));  // re-synchronised to the clock at sample 4 (0.02)
  const auto fail = compute_time_steps(imu, 0.01, with(kBadStepFail, kGapIntegrate));
  CHECK_THAT(fail.report.failure, Catch::Contains("sample 2"));
}

TEST_CASE("gaps: reported longest first, integrated, nominal or fail", "[engine][time_step]") {
  const auto imu = at_times({0.0, 0.0025, 0.02, 0.0225, 0.0315, 0.034});
  const auto integ = compute_time_steps(imu, 0.0025, with(kBadStepDrop, kGapIntegrate));
  CHECK(integ.report.gap_threshold_s == Approx(0.01));
  CHECK(integ.report.gaps == 1);  // 17.5 ms; the 9 ms step stays below the 10 ms threshold
  REQUIRE(integ.report.longest_gaps.size() == 1);
  CHECK(integ.report.longest_gaps[0].sample == 2);
  CHECK(integ.report.longest_gaps[0].step_s == Approx(0.0175));
  CHECK(integ.dt[2] == Approx(0.0175));
  CHECK(integ.report.max_step_s == Approx(0.0175));
  CHECK(integ.report.min_step_s == Approx(0.0025));
  CHECK(compute_time_steps(imu, 0.0025, with(kBadStepDrop, kGapNominal)).dt[2] == 0.0025);
  CHECK_THAT(compute_time_steps(imu, 0.0025, with(kBadStepDrop, kGapFail)).report.failure, Catch::Contains("sample 2"));
  CHECK_FALSE(compute_time_steps(imu, 0.0025, with(7, kGapIntegrate)).report.failure.empty());
}

TEST_CASE("durations in seconds become samples at the nominal rate", "[engine][time_step]") {
  CHECK(samples_in(2.0, 0.01) == 200);
  CHECK(samples_in(2.0, 0.0025) == 800);
  CHECK(samples_in(0.1, 0.0025) == 40);
  CHECK(samples_in(0.0001, 0.01) == 1);
}

TEST_CASE("the filter with timestamps: same as the fixed step on even samples, duplicates dropped",
          "[engine][time_step][iez]") {
  const auto walk = pdr::test::make_straight_walk(pdr::test::WalkSpec{});
  auto fixed = make_algorithm("15IEZ+ZARU");
  auto timed = make_algorithm("15IEZ+ZARU");
  REQUIRE(timed->set_parameter("time.use_timestamps", 1.0));
  const auto a = fixed->run(walk);
  const auto b = timed->run(walk);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK((a.n_pos.back() - b.n_pos.back()).norm() < 1e-9);  // t = k * 0.01 s: the same steps up to rounding
  auto dup = walk;                                         // a duplicated row, as x-io exports have
  dup.insert(dup.begin() + 500, walk[499]);
  const auto c = timed->run(dup);
  REQUIRE(c.ok());
  CHECK((c.n_pos.back() - b.n_pos.back()).norm() < 1e-9);
  REQUIRE(timed->set_parameter("time.bad_step_policy", kBadStepFail));
  CHECK_THAT(timed->run(dup).diag.failure, Catch::Contains("sample 500"));
}

TEST_CASE("a 400 Hz walk with missing samples is reconstructed from its timestamps", "[engine][time_step][iez]") {
  pdr::test::WalkSpec spec;
  spec.rate_hz = 400.0;
  const auto full = pdr::test::make_straight_walk(spec);
  ImuSeries uneven;  // every 5th sample lost: steps of 2.5 and 5 ms
  for (std::size_t k = 0; k < full.size(); ++k)
    if (k % 5 != 3) uneven.push_back(full[k]);
  const double length = spec.strides * spec.stride_m;  // 9.6 m along +x
  auto timed = make_algorithm("15IEZ+ZARU");
  for (const auto& [key, v] :
       {std::pair{"dt", 0.0025}, {"time.use_timestamps", 1.0}, {"alignment.seconds", 2.0}, {"stance.window_s", 0.1}})
    REQUIRE(timed->set_parameter(key, v));
  const auto r = timed->run(uneven);
  REQUIRE(r.ok());
  CHECK(std::abs(r.n_pos.back().x() - length) < 0.005);  // measured 1.7 mm
  auto fixed = timed->clone();                           // the same settings integrating a fixed 2.5 ms step
  REQUIRE(fixed->set_parameter("time.use_timestamps", 0.0));
  const auto f = fixed->run(uneven);
  REQUIRE(f.ok());
  CHECK(std::abs(f.n_pos.back().x() - length) > 2.0);  // measured 3.46 m: a fifth of the time is missing
}
