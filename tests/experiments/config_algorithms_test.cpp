#include "experiments/config_algorithms.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "datasets/input_error.hpp"
#include "engine/registry.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "reports/armse_tables.hpp"
#include "support/shared_data.hpp"
#include "support/sweep_config.hpp"

using pdr::datasets::InputError;
using pdr::experiments::DatasetKind;
using pdr::experiments::parse_sweep_config;

using pdr::test::error_line;
using pdr::test::kHead;

TEST_CASE("config: parameters in field units, validated once") {
  const auto c = parse_sweep_config(
      kHead + "  - {label: B, id: 9IEZ, parameters: {stance.gyro_threshold: 0.3}}\nconfigurations: [C33]\n", "t.yaml");
  REQUIRE(c.algorithms.size() == 2);
  const auto alg = pdr::experiments::build_algorithm(c.algorithms[1]);
  for (const auto& p : alg->parameters())
    if (p.key == "stance.gyro_threshold") CHECK(p.value_si == Approx(0.3 * p.to_si));
}

TEST_CASE("config: a unit written beside a parameter must be its unit") {
  std::string msg;
  const std::string alg = "  - label: B\n    id: 9IEZ\n    parameters:\n      stance.gyro_threshold: 0.6 # ";
  CHECK(error_line(kHead + alg + "rad/s\nconfigurations: [C33]\n") == 0);
  CHECK(error_line(kHead + alg + "deg/s\nconfigurations: [C33]\n", &msg) == 9);
  CHECK_THAT(msg, Catch::Contains("rad/s"));
}

TEST_CASE("config: configs/field.yaml runs every registered algorithm on every catalog dataset", "[shared]") {
  const auto c = pdr::experiments::load_sweep_config(std::string(PDR_SOURCE_DIR) + "/configs/field.yaml", std::nullopt,
                                                     pdr::test::shared_dir() + "/datasets");
  CHECK(c.datasets.size() == pdr::experiments::dataset_catalog().size());
  std::vector<std::string> ids;
  for (const auto& a : c.algorithms) ids.push_back(a.id);
  for (auto make : pdr::engine::algorithm_factories()) {
    const auto id = make()->id();
    INFO("algorithm " << id << " is registered but configs/field.yaml does not run it: add `- {label: " << id
                      << ", id: " << id << "}` under its algorithms");
    CHECK(std::find(ids.begin(), ids.end(), id) != ids.end());
  }
}

TEST_CASE("config: a grid's best_by names the metric of the best-value table, checked with its unit") {
  const std::string head = "datasets:\n  - kind: simulated\n    walks: 3\nconfigurations: [C33]\nalgorithms:\n";
  const std::string grid = "  - label: A\n    id: PYSHOE\n    grid: {stance.threshold: [1e6, 1e7]}\n";
  const auto plain = parse_sweep_config(head + grid, "t.yaml");
  REQUIRE(plain.algorithms.size() == 3);             // the entry's default run and two grid values
  CHECK(plain.algorithms[0].best_by == "armse_2d");  // the default
  const auto three = parse_sweep_config(head + grid + "    best_by: armse_3d  # m\n", "t.yaml");
  CHECK(three.algorithms[1].best_by == "armse_3d");
  CHECK(parse_sweep_config(head + grid + "    best_by: EP  # 1\n", "t.yaml").algorithms[0].best_by == "EP");
  CHECK(parse_sweep_config(head + grid + "    best_by: footstep_error_rms\n", "t.yaml").algorithms[0].best_by ==
        "footstep_error_rms");
  std::string msg;
  CHECK(error_line(head + grid + "    best_by: armse_4d  # m\n", &msg) == 9);
  CHECK_THAT(msg, Catch::Contains("t.yaml:9") && Catch::Contains("unknown best_by metric 'armse_4d'") &&
                      Catch::Contains("armse_2d, armse_3d, ate_2d"));
  CHECK(error_line(head + grid + "    best_by: armse_2d  # mm\n", &msg) == 9);
  CHECK_THAT(msg, Catch::Contains("best_by armse_2d is in m, but the comment says mm"));
  CHECK(error_line(head + "  - label: A\n    id: PYSHOE\n    best_by: armse_2d\n", &msg) == 8);
  CHECK_THAT(msg, Catch::Contains("this entry has no grid"));
}

TEST_CASE("config: configs/pyshoe-single.yaml gives every ZUPT filter PyShoe's own SHOE grid", "[shared]") {
  // The goal "one threshold for all trials" compares with PyShoe's filter at the best value of
  // its grid (run_threshold_optimization.py), so every entry must run exactly that grid, as
  // configs/pyshoe-grid.yaml writes it out; the IEZ filters use PyShoe's 20-sample alignment.
  const std::string data = pdr::test::shared_dir() + "/datasets";
  const auto single = pdr::experiments::load_sweep_config(std::string(PDR_SOURCE_DIR) + "/configs/pyshoe-single.yaml",
                                                          std::nullopt, data);
  const auto grid = pdr::experiments::load_sweep_config(std::string(PDR_SOURCE_DIR) + "/configs/pyshoe-grid.yaml",
                                                        std::nullopt, data);
  const auto values = [](const pdr::experiments::SweepConfig& c, const std::string& base) {
    std::vector<std::string> v;
    for (const auto& a : c.algorithms)
      if (a.grid_base == base && a.grid_value != pdr::reports::kGridDefaultValue) v.push_back(a.grid_value);
    return v;
  };
  const auto shoe = values(grid, "PYSHOE/shoe");
  const auto ared = values(grid, "PYSHOE/ared");
  REQUIRE(shoe.size() == 144);  // PyShoe's SHOE grid (pyshoe-grid.yaml's header)
  REQUIRE(ared.size() == 112);
  for (const char* id :
       {"PYSHOE", "PYSHOE+RTS", "9IEZ", "9IEZ+MAD", "15IEZ+ZARU", "15IEZ+ZARU+MAD", "9IEZ+RTS", "15IEZ+ZARU+RTS"})
    CHECK(values(single, std::string(id) + "/shoe") == shoe);
  for (const char* id : {"15IEZ+ZARU", "15IEZ+ZARU+RTS"}) CHECK(values(single, std::string(id) + "/ared") == ared);
  CHECK(single.algorithms.size() == 8 * (shoe.size() + 1) + 2 * (ared.size() + 1));  // + each entry's default run
  for (const auto& a : single.algorithms) {
    const auto has = [&](const std::string& key, const std::string& value) {
      return std::find(a.parameters.begin(), a.parameters.end(), std::make_pair(key, value)) != a.parameters.end();
    };
    CHECK((a.id.rfind("PYSHOE", 0) == 0 || has("alignment.samples", "20")));
    CHECK((has("stance.detector", "shoe") || has("stance.detector", "ared")));  // neither VICON nor labels
    CHECK_FALSE(has("floor.level", "true"));
  }
}
