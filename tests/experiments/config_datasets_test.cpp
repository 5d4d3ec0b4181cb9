#include "experiments/config_datasets.hpp"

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
