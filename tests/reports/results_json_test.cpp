#include "reports/results_json.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

using namespace pdr::reports;

namespace {
SweepResults sample() {
  SweepResults r;
  r.algorithms = {{"A", "9IEZ", {{"stance.gyro_threshold", "0.3"}}}};
  r.configurations = {"C33"};
  r.statistics.comparison_sets = {"same_algorithm"};
  r.statistics.comparison_pairs = {{"A@C33", "A@C33"}};
  r.provenance.config_hash = "00ff";
  r.provenance.total_jobs = 2;
  r.provenance.seeds = {7};
  r.provenance.settings_not_applied = {"format xio: alignment.seconds = 2 not applied: XIO has no such parameter"};
  r.grid_best_by = {{"P", "armse_3d"}};
  for (std::size_t j = 0; j < 2; ++j) {
    WalkRecord w;
    w.job = j;
    w.algorithm = "A";
    w.algorithm_id = "9IEZ";
    w.config = "C33";
    w.walk = "w" + std::to_string(j);
    w.EP = 0.1 / 3.0 + static_cast<double>(j);  // not exactly representable in decimal
    w.ED = -1.0 / 7.0;
    w.clipped_gyro = 12;
    w.trajectory = {{0.0f, 0.0f}, {1.5f, -2.25f}};
    if (j == 1) w.failure = "diverged, \"badly\"";
    r.walks.push_back(w);
  }
  return r;
}
}  // namespace

TEST_CASE("results.json: walks, options and provenance read back exactly") {
  const auto r = sample();
  const auto text = results_to_json(r);
  const auto back = results_from_json(text, "x.json");
  REQUIRE(back.walks.size() == 2);
  CHECK(back.walks[0].EP == r.walks[0].EP);  // bit-exact round trip
  CHECK(back.walks[1].ED == r.walks[1].ED);
  CHECK(back.walks[1].failure == r.walks[1].failure);
  CHECK(back.walks[0].clipped_gyro == 12);
  CHECK(back.algorithms[0].parameters == r.algorithms[0].parameters);
  CHECK(back.statistics.comparison_pairs == r.statistics.comparison_pairs);
  CHECK(back.provenance.seeds == r.provenance.seeds);
  CHECK(back.provenance.settings_not_applied == r.provenance.settings_not_applied);
  CHECK(back.grid_best_by == r.grid_best_by);  // merge and check rebuild the best-value table by it
  CHECK(back.walks[0].trajectory.empty());     // paths are not in results.json
  // the same records serialise to the same bytes (what merge relies on)
  CHECK(nlohmann::json::parse(results_to_json(back))["walks"].dump() == nlohmann::json::parse(text)["walks"].dump());
}

TEST_CASE("results.json: trajectories of a shard by job") {
  auto r = sample();
  const auto text = trajectories_to_json(r);
  for (auto& w : r.walks) w.trajectory.clear();
  trajectories_from_json(text, "t.json", r);
  REQUIRE(r.walks[1].trajectory.size() == 2);
  CHECK(r.walks[1].trajectory[1][1] == -2.25f);
}

TEST_CASE("results.json: other schemas and broken files are refused") {
  CHECK_THROWS_WITH(results_from_json("{\"schema_version\": 2}", "x.json"), Catch::Contains("schema_version 2"));
  CHECK_THROWS_WITH(results_from_json("{", "x.json"), Catch::Contains("x.json"));
  CHECK_THROWS_WITH(results_from_json("{\"schema_version\": 1}", "x.json"), Catch::Contains("provenance"));
}
