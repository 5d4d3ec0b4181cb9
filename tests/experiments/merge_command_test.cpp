// End to end: three shards merged give the outputs of one run.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::slurp;
using pdr::test::TempDir;

TEST_CASE("merge: 3 shards merged equal one run", "[shared]") {
  TempDir dir;
  const auto cfg = std::string(PDR_SOURCE_DIR) + "/configs/real.yaml";
  const auto data = pdr::test::shared_dir() + "/datasets/iez";
  const auto full = run_pdrbench(dir, {"run", cfg, "--data", data, "--out", dir.file("full")});
  REQUIRE(full.exit_code == 0);
  std::vector<std::string> merge_args{"merge"};
  for (int k = 1; k <= 3; ++k) {
    const auto out = dir.file("shard" + std::to_string(k));
    const auto r = run_pdrbench(dir, {"run", cfg, "--data", data, "--out", out, "--shard", std::to_string(k) + "/3"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    merge_args.push_back(out);
  }
  merge_args.insert(merge_args.end(), {"--out", dir.file("merged")});
  const auto m = run_pdrbench(dir, merge_args);
  INFO(m.err);
  REQUIRE(m.exit_code == 0);
  CHECK(m.out == full.out);  // Tables III and IV on stdout
  const auto a = nlohmann::json::parse(slurp(dir.file("full/results.json")));
  const auto b = nlohmann::json::parse(slurp(dir.file("merged/results.json")));
  CHECK(a["walks"].dump() == b["walks"].dump());
  CHECK(a["cells"] == b["cells"]);
  CHECK(a["welch_all_pairs"] == b["welch_all_pairs"]);
  CHECK(a["comparisons"] == b["comparisons"]);
  for (const char* f : {"tables.md", "walks.csv", "index.html", "figures/trajectories_C03.svg", "figures/box_EP_by_configuration.svg"})
    CHECK(slurp(dir.file(std::string("full/") + f)) == slurp(dir.file(std::string("merged/") + f)));
  // a missing shard is an error
  const auto bad = run_pdrbench(dir, {"merge", dir.file("shard1"), dir.file("shard3"), "--out", dir.file("bad")});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("missing"));
}
