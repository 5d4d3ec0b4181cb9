#include "experiments/walk.hpp"

#include <catch2/catch.hpp>

#include "experiments/algorithm_config.hpp"

using namespace pdr;

namespace {
/// A foot at rest for n samples at 100 Hz (gravity on z), with an optional jump of the clock.
datasets::Recording at_rest(std::size_t n, std::size_t jump_at = 0, double jump_s = 0.0) {
  datasets::Recording r;
  r.id = r.source = "rest.csv";
  for (std::size_t k = 0; k < n; ++k) {
    engine::ImuSample s;
    s.t_s = 0.01 * static_cast<double>(k) + (jump_at > 0 && k >= jump_at ? jump_s : 0.0);
    s.b_f = engine::Vec3(0.0, 0.0, 9.81);
    r.samples.push_back(s);
  }
  return r;
}

double parameter(const engine::Algorithm& a, const std::string& key) {
  for (const auto& p : a.parameters())
    if (p.key == key) return p.value_si / p.to_si;
  FAIL("no parameter " << key);
  return 0.0;
}
}  // namespace

TEST_CASE("walk configuration: the parameter file, then the format's settings, then --set", "[experiments][walk]") {
  datasets::CsvFormat f;
  f.name = "fast";
  f.algorithm_settings = {{"dt", "0.0025"}, {"time.use_timestamps", "true"}};
  auto a = experiments::make_algorithm_or_throw("9IEZ");
  experiments::configure_walk_algorithm(*a, &f, "", {"dt=0.005"});
  CHECK(parameter(*a, "dt") == 0.005);  // the assignment over the format's default
  CHECK(parameter(*a, "time.use_timestamps") == 1.0);
  const std::string params = std::string(PDR_SOURCE_DIR) + "/configs/algorithms.yaml";
  auto b = experiments::make_algorithm_or_throw("9IEZ");
  experiments::configure_walk_algorithm(*b, &f, params, {});
  CHECK(parameter(*b, "dt") == 0.0025);  // the format's step over the file's 0.01 s
  CHECK(parameter(*b, "ekf.sigma_zupt") == 0.01);  // the file's other values stay
  for (const char* id : {"XIO", "PYSHOE"}) {  // common dt 0.01, PYSHOE's own section dt 0.005
    INFO(id);
    auto c = experiments::make_algorithm_or_throw(id);
    experiments::configure_walk_algorithm(*c, &f, params, {});
    CHECK(parameter(*c, "dt") == 0.0025);
    experiments::configure_walk_algorithm(*c, &f, params, {"dt=0.005"});
    CHECK(parameter(*c, "dt") == 0.005);  // --set names this walk: over the format
  }
  CHECK_THROWS_WITH(experiments::configure_walk_algorithm(*b, nullptr, "", {"dt"}), Catch::Contains("key=value"));
}

TEST_CASE("walk record: the metrics walk prints, format null for arrays", "[experiments][walk]") {
  const auto rec = at_rest(600);
  const auto a = experiments::make_algorithm_or_throw("9IEZ");
  const auto w = experiments::run_walk(*a, rec, "rest.csv", "");
  REQUIRE(w.failure.empty());
  const auto& j = w.record;
  CHECK(j["file"] == "rest.csv");
  CHECK(j["format"].is_null());
  CHECK(j["config"].is_null());
  CHECK(j["samples"] == 600);
  CHECK(j["stationary_samples"] == 600);  // at rest throughout
  CHECK(j["EP"].is_null());  // no walk length: none assumed
  auto known = rec;
  known.true_length_m = 22.1;
  const auto k = experiments::run_walk(*a, known, "rest.csv", "").record;
  CHECK(k["EP"].get<double>() == k["displacement_2d_m"].get<double>() / 22.1);  // eq. (30)
  CHECK(j["time_steps"]["steps"] == 599);
  CHECK(experiments::run_walk(*a, rec, "rest.csv", "si").record["format"] == "si");
}

TEST_CASE("walk: a failed run names the file and the algorithm, time gaps warn", "[experiments][walk]") {
  const auto a = experiments::make_algorithm_or_throw("15IEZ+ZARU");
  const auto failed = experiments::run_walk(*a, at_rest(5), "short.csv", "si");
  CHECK_THAT(failed.failure, Catch::StartsWith("short.csv: 15IEZ+ZARU failed: "));
  CHECK(failed.record.is_null());

  auto timed = experiments::make_algorithm_or_throw("9IEZ");
  experiments::set_field_parameter(*timed, "time.use_timestamps", "true");
  const auto gap = experiments::run_walk(*timed, at_rest(600, 300, 0.2), "gap.csv", "si");
  REQUIRE(gap.warnings.size() == 1);
  CHECK_THAT(gap.warnings[0], Catch::StartsWith("gap.csv: 1 time steps longer than 40 ms (longest 210 ms)"));
  CHECK(experiments::run_walk(*a, at_rest(600, 300, 0.2), "gap.csv", "si").warnings.empty());  // fixed step
}

TEST_CASE("walk: time_steps reports the policy the algorithm applies (XIO keeps every row)", "[experiments][walk]") {
  auto rec = at_rest(600);
  rec.samples[200].t_s = rec.samples[199].t_s;  // a duplicated row (x-io's)
  rec.samples[400].t_s = rec.samples[398].t_s;  // a step backwards
  auto timed = experiments::make_algorithm_or_throw("9IEZ");
  experiments::set_field_parameter(*timed, "time.use_timestamps", "true");
  const auto iez = experiments::run_walk(*timed, rec, "rest.csv", "si");
  REQUIRE(iez.failure.empty());
  CHECK(iez.record["time_steps"]["bad_step_policy"] == "drop");  // time_step.hpp's default
  CHECK(iez.record["time_steps"]["zero_steps"] == 1);
  CHECK(iez.record["time_steps"]["negative_steps"] == 1);
  // XIO has no time.* policy: it integrates every recorded step, zero and negative ones included
  // (docs/methods/xio-gait-tracking.md s3), and says so.
  const auto xio = experiments::run_walk(*experiments::make_algorithm_or_throw("XIO"), rec, "rest.csv", "si");
  REQUIRE(xio.failure.empty());
  CHECK(xio.record["time_steps"]["bad_step_policy"] == "keep");
  CHECK(xio.record["time_steps"]["gap_policy"] == "integrate");
  REQUIRE(xio.warnings.size() == 1);
  CHECK_THAT(xio.warnings[0], Catch::EndsWith("1 time steps backwards; policy keep"));
}
