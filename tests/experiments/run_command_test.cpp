// End to end: pdrbench run on the real walks.
#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include <sstream>

#include "datasets/sim/simulated_dataset.hpp"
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
  const auto r =
      run_pdrbench(dir, {"run", std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml", "--out", blocker + "/sub"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("output folder"));
  CHECK(r.out.empty());
}

TEST_CASE("run: a bad config exits 2 naming file and line") {
  TempDir dir;
  const auto cfg =
      dir.write("bad.yaml", "datasets: [{kind: simulated}]\nalgorithms: [{id: 9IEZ}]\nconfigurations: [C99]\n");
  const auto r = run_pdrbench(dir, {"run", cfg, "--out", dir.file("out")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.yaml:3") && Catch::Contains("C99"));
}

TEST_CASE(
    "run: a user folder (format file, description with a closed-loop truth, sweep) gives every walk's final "
    "displacement, EP and ED empty") {
  // Simulated walks written in a foreign layout: tabs, a packet counter, g and deg/s.
  const pdr::test::TempDir d;
  pdr::datasets::sim::SimulationRequest req;
  req.config = {3, 3};
  for (int i = 1; i <= 2; ++i) {
    const auto rec = pdr::datasets::sim::to_recording(pdr::datasets::sim::simulate_walk(req, i), 1, req.config);
    std::string text = "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n";
    char buf[256];
    for (std::size_t k = 0; k < rec.samples.size(); ++k) {
      const auto& s = rec.samples[k];
      std::snprintf(buf, sizeof buf, "%zu\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\t%.9g\n", 500 + k, s.b_f.x() / 9.80665,
                    s.b_f.y() / 9.80665, s.b_f.z() / 9.80665, s.b_omega.x() * 57.29577951308232,
                    s.b_omega.y() * 57.29577951308232, s.b_omega.z() * 57.29577951308232);
      text += buf;
    }
    d.write("walks/trial0" + std::to_string(i) + "_rf.txt", text);
  }
  d.write("walks/notes_lf.txt", "not matched by the glob\n");
  d.write("my-format.yaml",
          "name: my-logger\ndelimiter: \"\\t\"\nheader: true\ntime: {column: PacketCounter, unit: samples}\n"
          "nominal_rate: 100  # Hz\naccel: {columns: [Acc_X, Acc_Y, Acc_Z], unit: g, g: 9.80665}\n"
          "gyro: {columns: [Gyr_X, Gyr_Y, Gyr_Z], unit: deg/s}\n");
  d.write("my-walks.yaml",
          "name: my-walks\nformat: my-format.yaml\nfiles: \"walks/*_rf.txt\"\ntruth: {closed_loop: true}\n");
  const auto sweep =
      d.write("sweep.yaml", "datasets: [{description: my-walks.yaml}]\nalgorithms: [{id: 9IEZ}, {id: 15IEZ+ZARU}]\n");
  const auto r = run_pdrbench(d, {"run", sweep, "--out", d.file("out")});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  std::istringstream csv(pdr::test::slurp(d.file("out/walks.csv")));
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> cols;
  for (std::istringstream h(line); std::getline(h, line, ',');) cols.push_back(line);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
  };
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    for (std::istringstream l(line); std::getline(l, line, ',');) f.push_back(line);
    f.resize(cols.size());
    ++rows;
    CHECK(f[col("dataset")] == "my-walks");
    CHECK(f[col("truth_kind")] == "closed_loop");
    CHECK(f[col("EP")].empty());
    CHECK(f[col("ED")].empty());
    REQUIRE_FALSE(f[col("final_displacement_2d_m")].empty());
    // The simulated loop closes: the estimate ends within a metre of its start.
    CHECK(std::stod(f[col("final_displacement_2d_m")]) < 1.0);
  }
  CHECK(rows == 4);  // 2 walks x 2 algorithms; notes_lf.txt is not a walk
  // figures/ draws the dataset: its walks' final displacement by algorithm
  CHECK(std::filesystem::exists(d.file("out/figures/box_my-walks_final_displacement_3d_m.svg")));
  CHECK(std::filesystem::exists(d.file("out/figures/trajectory_my-walks.svg")));  // start and end of each loop
}

TEST_CASE("run: a tab-separated file read with the default delimiter names the delimiter it tried") {
  const pdr::test::TempDir d;
  d.write("w.txt", "PacketCounter\tAcc_X\tAcc_Y\tAcc_Z\tGyr_X\tGyr_Y\tGyr_Z\n0\t0\t0\t1\t0\t0\t0\n");
  const auto fmt = d.write(
      "f.yaml",
      "header: true\ntime: {column: PacketCounter, unit: samples}\nnominal_rate: 100  # Hz\n"
      "accel: {columns: [Acc_X, Acc_Y, Acc_Z], unit: g}\ngyro: {columns: [Gyr_X, Gyr_Y, Gyr_Z], unit: deg/s}\n");
  const auto r = run_pdrbench(d, {"walk", d.file("w.txt"), "--format", fmt});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err,
             Catch::Contains("header lacks column 'PacketCounter'") && Catch::Contains("one field when split at ','"));
}
