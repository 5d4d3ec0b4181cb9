#include "experiments/config.hpp"

#include <algorithm>
#include <catch2/catch.hpp>

#include "datasets/input_error.hpp"
#include "engine/registry.hpp"
#include "datasets/catalog/dataset_catalog.hpp"
#include "reports/armse_tables.hpp"
#include "support/shared_data.hpp"

using pdr::datasets::InputError;
using pdr::experiments::DatasetKind;
using pdr::experiments::parse_sweep_config;

namespace {
const std::string kHead =
    "datasets:\n"
    "  - kind: simulated\n"
    "    walks: 3\n"
    "algorithms:\n"
    "  - {label: A, id: 9IEZ}\n";

/// The line of the InputError a config raises (0 when it raised none).
std::size_t error_line(const std::string& text, std::string* message = nullptr) {
  try {
    parse_sweep_config(text, "t.yaml");
  } catch (const InputError& e) {
    if (message) *message = e.what();
    return e.line();
  }
  return 0;
}
}  // namespace

TEST_CASE("config: the paper's experiment as configs/paper.yaml states it") {
  const auto c = pdr::experiments::load_sweep_config(std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml");
  REQUIRE(c.algorithms.size() == 4);
  CHECK(c.algorithms[3].label == "15IEZ+ZARU+MAD");
  REQUIRE(c.configurations.size() == 4);
  CHECK(pdr::engine::config_code(c.configurations[1]) == "C03");
  REQUIRE(c.datasets.size() == 1);
  CHECK(c.datasets[0].kind == DatasetKind::kSimulated);
  CHECK(c.datasets[0].walks == 30);
  CHECK(c.datasets[0].length_m == 22.1);
  CHECK(c.statistics.outlier_k == 3.0);
  CHECK(c.statistics.comparison_pairs.size() == 1);
}

TEST_CASE("config: parameters in field units, validated once") {
  const auto c = parse_sweep_config(
      kHead + "  - {label: B, id: 9IEZ, parameters: {stance.gyro_threshold: 0.3}}\nconfigurations: [C33]\n", "t.yaml");
  REQUIRE(c.algorithms.size() == 2);
  const auto alg = pdr::experiments::build_algorithm(c.algorithms[1]);
  for (const auto& p : alg->parameters())
    if (p.key == "stance.gyro_threshold") CHECK(p.value_si == Approx(0.3 * p.to_si));
}

TEST_CASE("config: errors name the line") {
  std::string msg;
  CHECK(error_line(kHead + "configurations: [C33]\nbogus: 1\n", &msg) == 7);
  CHECK_THAT(msg, Catch::Contains("unknown key 'bogus'"));
  CHECK(error_line("datasets:\n  - kind: simulated\n    wlaks: 3\nalgorithms: [{id: 9IEZ}]\nconfigurations: [C33]\n") ==
        3);
  CHECK(error_line(kHead + "configurations: [C33, C44]\n", &msg) == 6);
  CHECK_THAT(msg, Catch::Contains("C44"));
  CHECK(error_line("datasets: [{kind: simulated}]\nalgorithms:\n  - {id: 10IEZ}\nconfigurations: [C33]\n", &msg) == 3);
  CHECK_THAT(msg, Catch::Contains("registered"));
  CHECK(
      error_line(kHead + "  - {label: B, id: 9IEZ, parameters: {stance.gyro_threshold: -0.6}}\nconfigurations: [C33]\n",
                 &msg) == 6);
  CHECK_THAT(msg, Catch::Contains("negative"));
  CHECK(error_line(kHead + "configurations: [C33]\nstatistics: {alpha: 1.5}\n", &msg) == 7);
  CHECK_THAT(msg, Catch::Contains("(0, 1)"));
  CHECK(error_line(kHead + "  - {label: A, id: 9IEZ+MAD}\nconfigurations: [C33]\n", &msg) == 6);
  CHECK_THAT(msg, Catch::Contains("twice"));
  CHECK(
      error_line(
          "datasets:\n  - kind: real\n    path: /nonexistent/walks\nalgorithms: [{id: 9IEZ}]\nconfigurations: [C33]\n",
          &msg) == 3);
  CHECK_THAT(msg, Catch::Contains("/nonexistent/walks"));
  CHECK(error_line(kHead + "configurations: [C33]\nstatistics: {outliers: {k: -3}}\n") == 7);
  CHECK(error_line(kHead + "configurations: [C33]\nstatistics:\n  comparisons: [{a: A@C33, b: A@C00}]\n", &msg) == 8);
  CHECK_THAT(msg, Catch::Contains("C00"));
  CHECK(error_line("datasets: [\n") > 0);
}

TEST_CASE("config: a unit written beside a parameter must be its unit") {
  std::string msg;
  const std::string alg = "  - label: B\n    id: 9IEZ\n    parameters:\n      stance.gyro_threshold: 0.6 # ";
  CHECK(error_line(kHead + alg + "rad/s\nconfigurations: [C33]\n") == 0);
  CHECK(error_line(kHead + alg + "deg/s\nconfigurations: [C33]\n", &msg) == 9);
  CHECK_THAT(msg, Catch::Contains("rad/s"));
}

TEST_CASE("config: --data replaces the folder of real walks", "[shared]") {
  const auto c = parse_sweep_config(
      "datasets: [{kind: real, path: /nonexistent}]\nalgorithms: [{id: 9IEZ}]\nconfigurations: [C33]\n", "t.yaml",
      pdr::test::shared_dir() + "/datasets/iez");
  CHECK(c.datasets[0].path == pdr::test::shared_dir() + "/datasets/iez");
}

TEST_CASE("config: a catalog dataset by name, found below the data root", "[shared]") {
  const auto root = pdr::test::shared_dir() + "/datasets";
  const auto c = parse_sweep_config("datasets:\n  - {name: gdin}\n  - {name: xio}\nalgorithms: [{id: 9IEZ}]\n",
                                    "f.yaml", std::nullopt, root);
  REQUIRE(c.datasets.size() == 2);
  CHECK(c.datasets[0].kind == DatasetKind::kCatalog);
  CHECK(c.datasets[0].files.size() == 13);
  CHECK(c.datasets[1].files.size() == 2);
  CHECK(c.configurations.empty());  // not needed when every dataset is a catalog one
  std::string msg;
  try {
    parse_sweep_config("datasets:\n  - {name: gdim}\nalgorithms: [{id: 9IEZ}]\n", "f.yaml", std::nullopt, root);
  } catch (const pdr::datasets::InputError& e) {
    msg = e.what();
  }
  CHECK_THAT(
      msg, Catch::Contains("f.yaml:2") && Catch::Contains("unknown dataset 'gdim'") && Catch::Contains("pyshoe-vicon"));
  msg.clear();
  try {
    parse_sweep_config("datasets:\n  - {name: gdin}\nalgorithms: [{id: 9IEZ}]\n", "f.yaml", std::nullopt,
                       root + "/iez");
  } catch (const pdr::datasets::InputError& e) {
    msg = e.what();
  }
  CHECK_THAT(msg, Catch::Contains("f.yaml:2") && Catch::Contains("no files of dataset gdin in " + root + "/iez/gdin"));
  // A root that is no folder at all is refused before any dataset is looked for.
  CHECK_THROWS_WITH(parse_sweep_config("datasets:\n  - {name: gdin}\nalgorithms: [{id: 9IEZ}]\n", "f.yaml",
                                       std::nullopt, "/nonexistent"),
                    Catch::Contains("data root /nonexistent (--data-root) does not exist"));
  msg.clear();
  try {
    parse_sweep_config("datasets:\n  - {name: gdin, walks: 3}\nalgorithms: [{id: 9IEZ}]\n", "f.yaml", std::nullopt,
                       root);
  } catch (const pdr::datasets::InputError& e) {
    msg = e.what();
  }
  CHECK_THAT(msg, Catch::Contains("unknown key 'walks'"));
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
