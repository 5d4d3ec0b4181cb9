#include "experiments/algorithm_params.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <regex>
#include <sstream>

#include "datasets/input_error.hpp"
#include "engine/registry.hpp"

using namespace pdr;

namespace {
const std::string kFile = std::string(PDR_SOURCE_DIR) + "/configs/algorithms.yaml";

const engine::ParameterInfo* find(const std::vector<engine::ParameterInfo>& ps, const std::string& key) {
  for (const auto& p : ps)
    if (p.key == key) return &p;
  return nullptr;
}
}  // namespace

TEST_CASE("configs/algorithms.yaml holds the compiled defaults of every algorithm", "[experiments][params]") {
  const auto file = experiments::load_algorithm_params(kFile);
  for (auto make : engine::algorithm_factories()) {
    const auto defaults = make();
    auto loaded = make();
    INFO("algorithm " << defaults->id() << ": its section of configs/algorithms.yaml must hold its compiled defaults");
    experiments::apply_algorithm_params(*loaded, file);
    const auto a = defaults->parameters(), b = loaded->parameters();
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      INFO(a[i].key);
      CHECK(b[i].value_si == Approx(a[i].value_si).epsilon(1e-12));
    }
  }
}

TEST_CASE("every value in configs/algorithms.yaml carries its parameter's unit", "[experiments][params]") {
  std::ifstream in(kFile);
  REQUIRE(in);
  const auto params = engine::make_algorithm("15IEZ+ZARU+MAD")->parameters();
  const std::regex line_re(R"(^\s*([a-z_.]+):\s*\S+\s*#\s*(\S+))");
  std::string line;
  int checked = 0;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, line_re)) continue;
    const auto* p = find(params, m[1]);
    REQUIRE(p != nullptr);
    INFO(line);
    CHECK(m[2] == p->unit);
    ++checked;
  }
  CHECK(checked > 20);
}

TEST_CASE("field units are converted to SI once", "[experiments][params]") {
  const auto file = experiments::parse_algorithm_params("15IEZ+ZARU:\n  ekf.prior_accel_bias: 10 # mg\n", "t.yaml");
  auto a = engine::make_algorithm("15IEZ+ZARU");
  experiments::apply_algorithm_params(*a, file);
  CHECK(find(a->parameters(), "ekf.prior_accel_bias")->value_si == Approx(10 * 9.81e-3));
}

TEST_CASE("parameter files reject unknown ids, unknown keys and bad values with file:line", "[experiments][params]") {
  using Catch::Contains;
  CHECK_THROWS_WITH(experiments::parse_algorithm_params("9IEZ:\n  stance.gyro_treshold: 0.6\n", "a.yaml"),
                    Contains("a.yaml:2") && Contains("unknown parameter 'stance.gyro_treshold'"));
  CHECK_THROWS_WITH(experiments::parse_algorithm_params("common:\n  x: 1\nNOPE:\n  dt: 0.01\n", "b.yaml"),
                    Contains("b.yaml:2"));
  CHECK_THROWS_WITH(experiments::parse_algorithm_params("NOPE:\n  dt: 0.01\n", "c.yaml"),
                    Contains("c.yaml:1") && Contains("unknown algorithm 'NOPE'"));
  CHECK_THROWS_WITH(experiments::parse_algorithm_params("9IEZ:\n  stance:\n    window: -3\n", "d.yaml"),
                    Contains("d.yaml:3") && Contains("stance.window"));
  CHECK_THROWS_WITH(experiments::parse_algorithm_params("9IEZ:\n  dt: fast\n", "e.yaml"),
                    Contains("e.yaml:2") && Contains("needs a number"));
  CHECK_THROWS_AS(experiments::parse_algorithm_params("9IEZ: [1, 2\n", "f.yaml"), datasets::InputError);
}
