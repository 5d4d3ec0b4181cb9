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

TEST_CASE("walk configuration: format defaults, then the parameter file, then --set", "[experiments][walk]") {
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
  CHECK(parameter(*b, "dt") == 0.01);  // the file's value over the format's default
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
  CHECK(j["EP"].get<double>() == j["displacement_2d_m"].get<double>() / 22.1);  // eq. (30)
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
