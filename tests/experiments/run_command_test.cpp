// End to end: pdrbench run on the real walks.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::TempDir;

TEST_CASE("run: real walks write every output and print Tables III and IV", "[shared]") {
  TempDir dir;
  const auto data = pdr::test::shared_dir() + "/datasets/iez";
  pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto r = run_pdrbench(dir, {"run", std::string(PDR_SOURCE_DIR) + "/configs/real.yaml", "--out", dir.file("out"),
                                    "--data", data, "--threads", "2"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("Table III") && Catch::Contains("Table IV") && Catch::Contains("(0.02263)"));
  for (const char* f : {"results.json", "tables.md", "walks.csv", "index.html", "figures/trajectories_C33.svg",
                        "figures/box_EP_by_algorithm.svg", "figures/box_abs_ED_by_algorithm_configuration.svg"})
    CHECK(std::filesystem::exists(dir.file(std::string("out/") + f)));
  CHECK_FALSE(std::filesystem::exists(dir.file("out/trajectories.json")));  // only shards keep paths
  const auto j = nlohmann::json::parse(pdr::test::slurp(dir.file("out/results.json")));
  CHECK(j["schema_version"] == 1);
  CHECK(j["walks"].size() == 4 * 14 * 2);
  CHECK(j["failed_walks"] == 0);
  CHECK(j["cells"].size() == 4 * 14);
  CHECK(j["welch_all_pairs"].size() == 2 * (56 * 55 / 2));
  CHECK(j["provenance"]["datasets"][0].get<std::string>().find(data) != std::string::npos);
  // n = 2 per cell: Shapiro-Wilk says why it is missing
  CHECK(j["cells"][0]["EP"]["shapiro_wilk"]["not_computed"].get<std::string>().find("3 <= n") != std::string::npos);
  const auto csv = pdr::test::slurp(dir.file("out/walks.csv"));
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 1 + 4 * 14 * 2);
}

TEST_CASE("run: an unwritable --out is refused before any work") {
  TempDir dir;
  const auto blocker = dir.write("file", "x");
  const auto r = run_pdrbench(dir, {"run", std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml", "--out", blocker + "/sub"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("output folder"));
  CHECK(r.out.empty());
}

TEST_CASE("run: a bad config exits 2 naming file and line") {
  TempDir dir;
  const auto cfg = dir.write("bad.yaml", "datasets: [{kind: simulated}]\nalgorithms: [{id: 9IEZ}]\nconfigurations: [C99]\n");
  const auto r = run_pdrbench(dir, {"run", cfg, "--out", dir.file("out")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.yaml:3") && Catch::Contains("C99"));
}
