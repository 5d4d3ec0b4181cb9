#include "experiments/config.hpp"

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
