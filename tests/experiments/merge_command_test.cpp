// End to end: shards merged give the outputs of one run.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::slurp;
using pdr::test::TempDir;

namespace {
/// Runs `config` whole and in 3 shards, merges the shards given in the order 3, 1, 2 (merge must
/// restore job order) and compares every output.
void check_three_shards(const std::string& config, std::vector<std::string> data_args) {
  TempDir dir;
  auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"run", config, "--out", out};
    args.insert(args.end(), data_args.begin(), data_args.end());
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_pdrbench(dir, args);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return r;
  };
  const auto full = run(dir.file("full"), {});
  for (int k = 1; k <= 3; ++k) {
    // a shard holds its walks and what merge needs, no statistics of its partial data
    const auto s = run(dir.file("shard" + std::to_string(k)), {"--shard", std::to_string(k) + "/3"});
    CHECK(s.out.empty());
    const auto j = nlohmann::json::parse(slurp(dir.file("shard" + std::to_string(k) + "/results.json")));
    CHECK(j["partial"]["shard"] == std::to_string(k) + "/3");
    CHECK_FALSE(j.contains("cells"));
    CHECK_FALSE(std::filesystem::exists(dir.file("shard" + std::to_string(k) + "/tables.md")));
    CHECK(std::filesystem::exists(dir.file("shard" + std::to_string(k) + "/trajectories.json")));
  }
  const auto m = run_pdrbench(
      dir, {"merge", dir.file("shard3"), dir.file("shard1"), dir.file("shard2"), "--out", dir.file("merged")});
  INFO(m.err);
  REQUIRE(m.exit_code == 0);
  CHECK(m.out == full.out);  // Tables III and IV on stdout
  const auto a = nlohmann::json::parse(slurp(dir.file("full/results.json")));
  const auto b = nlohmann::json::parse(slurp(dir.file("merged/results.json")));
  CHECK(a["walks"].dump() == b["walks"].dump());
  CHECK(a["cells"] == b["cells"]);
  CHECK(a["welch_all_pairs"] == b["welch_all_pairs"]);
  CHECK(a["comparisons"] == b["comparisons"]);
  for (const char* f :
       {"tables.md", "walks.csv", "index.html", "figures/trajectories_C03.svg", "figures/box_EP_by_configuration.svg"})
    CHECK(slurp(dir.file(std::string("full/") + f)) == slurp(dir.file(std::string("merged/") + f)));
  // a missing shard is an error naming it, and leaves no output folder
  const auto bad = run_pdrbench(dir, {"merge", dir.file("shard1"), dir.file("shard3"), "--out", dir.file("bad")});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("shard 2/3: no results.json"));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad")));
  std::filesystem::remove(dir.file("shard2/results.json"));  // a shard that failed before its last write
  const auto failed = run_pdrbench(
      dir, {"merge", dir.file("shard1"), dir.file("shard2"), dir.file("shard3"), "--out", dir.file("bad")});
  CHECK(failed.exit_code == 2);
  CHECK_THAT(failed.err, Catch::Contains("shard 2/3: no results.json") && Catch::Contains(dir.file("shard2")));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad")));
  // the results of a whole run are not a shard
  const auto whole = run_pdrbench(dir, {"merge", dir.file("full"), "--out", dir.file("bad")});
  CHECK(whole.exit_code == 2);
  CHECK_THAT(whole.err, Catch::Contains("not a shard's results"));
}
}  // namespace

TEST_CASE("merge: the paper sweep in 3 shards merged equals one run, statistics recomputed") {
  // 30 walks per cell: outlier removal and Shapiro-Wilk run on the union, and the shard
  // boundaries (jobs 160 and 320 of 480) split the C03 and C30 cells between shards.
  const auto cfg = std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml";
  check_three_shards(cfg, {});
  // What the merged statistics rest on (the full run, compared above cell by cell): n = 30 per
  // cell, Shapiro-Wilk computed, and outliers removed somewhere.
  TempDir dir;
  REQUIRE(run_pdrbench(dir, {"run", cfg, "--out", dir.file("full")}).exit_code == 0);
  const auto j = nlohmann::json::parse(slurp(dir.file("full/results.json")));
  std::size_t removed = 0;
  for (const auto& c : j["cells"])
    for (const char* metric : {"EP", "abs_ED"}) {
      CHECK(c[metric]["n_valid"] == 30);
      CHECK(c[metric]["shapiro_wilk"]["W"].is_number());
      removed += c[metric]["removed_outliers"].size();
    }
  CHECK(removed > 0);
}

TEST_CASE("merge: figures: false in the config, no figures in the merge, as in one run") {
  TempDir dir;
  std::ifstream in(std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto shrunk = std::regex_replace(std::regex_replace(text, std::regex("walks: 30 "), "walks: 4 "),
                                         std::regex("figures: true"), "figures: false");
  REQUIRE(shrunk != text);
  const auto cfg = dir.write("small.yaml", shrunk);
  REQUIRE(run_pdrbench(dir, {"run", cfg, "--out", dir.file("full")}).exit_code == 0);
  for (const char* k : {"1", "2"})
    REQUIRE(run_pdrbench(dir, {"run", cfg, "--shard", std::string(k) + "/2", "--out", dir.file(std::string("s") + k)})
                .exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("s1/trajectories.json")));  // no figures to draw
  const auto m = run_pdrbench(dir, {"merge", dir.file("s1"), dir.file("s2"), "--out", dir.file("merged")});
  INFO(m.err);
  REQUIRE(m.exit_code == 0);
  CHECK_FALSE(std::filesystem::exists(dir.file("full/figures")));
  CHECK_FALSE(std::filesystem::exists(dir.file("merged/figures")));
  for (const char* f : {"tables.md", "walks.csv", "index.html"})
    CHECK(slurp(dir.file(std::string("full/") + f)) == slurp(dir.file(std::string("merged/") + f)));
}

TEST_CASE("merge: the real walks in 3 shards merged equal one run", "[shared]") {
  check_three_shards(std::string(PDR_SOURCE_DIR) + "/configs/real.yaml",
                     {"--data", pdr::test::shared_dir() + "/datasets/iez"});
}
