#include "experiments/sweep_run.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

#include "reports/atomic_file.hpp"
#include "support/pdrbench_exe.hpp"

using namespace pdr::experiments;

TEST_CASE("sweep_run: a whole sweep gets its statistics and every output, a shard its walks only", "[experiments]") {
  const pdr::test::TempDir dir;
  const auto c = parse_sweep_config(
      "datasets: [{kind: simulated, walks: 3}]\nconfigurations: [C33]\nalgorithms: [{id: 9IEZ}]\n", dir.file("t.yaml"));
  const auto whole = run_and_write(c, RunOptions{}, {dir.file("whole"), false});
  CHECK(whole.walks.size() == 3);      // 3 walks of IMU 1
  REQUIRE_FALSE(whole.cells.empty());  // the statistics were computed
  CHECK(whole.cells[0].n_walks == 3);
  CHECK(std::filesystem::exists(dir.file("whole/tables.md")));
  CHECK(std::filesystem::exists(dir.file("whole/walks.csv")));
  RunOptions shard;
  shard.shard = parse_shard("1/2");
  pdr::reports::ensure_writable_dir(dir.file("part"));  // as the callers do, before any work
  const auto part = run_and_write(c, shard, {dir.file("part"), false});
  CHECK(part.walks.size() == 1);  // jobs 0 .. 1 of 3
  CHECK(part.cells.empty());      // merge computes them over all shards
  CHECK(std::filesystem::exists(dir.file("part/results.json")));
  CHECK_FALSE(std::filesystem::exists(dir.file("part/tables.md")));
  CHECK(run_and_write(c, RunOptions{}, {"", false}).walks.size() == 3);  // nothing written without a folder
}
