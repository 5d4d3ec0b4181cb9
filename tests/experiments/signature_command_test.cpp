// End to end: pdrbench signature measures real and simulated sets side by side, as a table and JSON.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::slurp;
using pdr::test::TempDir;

TEST_CASE("signature: a real walk beside simulated ones, table and JSON", "[shared]") {
  TempDir dir;
  REQUIRE(run_pdrbench(dir, {"simulate", "-c", "C33", "-n", "3", "--seed", "1", "-o", dir.file("sim")}).exit_code == 0);
  const std::string real = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  const auto r = run_pdrbench(
      dir, {"signature", real, "--vs", dir.file("sim/conf-3333-sim1-01.csv"), dir.file("sim/conf-3333-sim1-02.csv"),
            dir.file("sim/conf-3333-sim1-03.csv"), "--json", dir.file("sig.json")});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("stance_fraction") && Catch::Contains("--vs median"));
  const auto j = nlohmann::json::parse(slurp(dir.file("sig.json")));
  const auto& a = j["files"]["quantities"];
  const auto& b = j["vs"]["quantities"];
  CHECK(a["strides"]["recordings"] == 2);  // both IMUs of the real file
  CHECK(b["strides"]["recordings"] == 6);
  // docs/methods/simulator.md s1: stance 0.314-0.336 of the walking time, toe-off gyro-y peak 283-442 deg/s.
  for (const auto* q : {&a, &b}) {
    CHECK((*q)["stance_fraction"]["median"].get<double>() == Approx(0.326).margin(0.02));
    CHECK((*q)["gy_toe_off_dps"]["median"].get<double>() > 283.0);
    CHECK((*q)["gy_toe_off_dps"]["median"].get<double>() < 442.0);
  }
}

TEST_CASE("signature --by-config: each configuration's medians against the first set's range", "[shared]") {
  TempDir dir;
  for (const std::string c : {"C03", "C30"})
    REQUIRE(run_pdrbench(dir, {"simulate", "-c", c, "-n", "2", "--seed", "1", "-o", dir.file("sim")}).exit_code == 0);
  const auto r =
      run_pdrbench(dir, {"signature", pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv"),
                         "--vs", dir.file("sim/conf-0303-sim1-01.csv"), dir.file("sim/conf-0303-sim1-02.csv"),
                         dir.file("sim/conf-3030-sim1-01.csv"), dir.file("sim/conf-3030-sim1-02.csv"), "--by-config",
                         "--json", dir.file("sig.json")});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("configuration medians outside the FILES range (2 configurations)"));
  const auto by = nlohmann::json::parse(slurp(dir.file("sig.json")))["vs_medians_by_config"];
  REQUIRE(by.contains("C03"));
  REQUIRE(by.contains("C30"));
  // +-250 deg/s clips the toe-off on every stride; +-2000 deg/s never does.
  CHECK(by["C30"]["clipped_gyro_per_stride"].get<double>() > 5.0);
  CHECK(by["C03"]["clipped_gyro_per_stride"].get<double>() == 0.0);
}

TEST_CASE("signature --by-config: simulated walks of the paper's configurations lie inside the real range",
          "[shared]") {
  // The simulator's acceptance (docs/methods/simulator.md s5): every
  // quantity of the table, measured on the simulated walks of each configuration, lands inside
  // the range of the 14 real files. 0 of 768 medians were measured outside (30 walks of each of
  // 16 configurations, seed 1); here 10 walks of each paper configuration, 0 of 200 outside (the
  // ZUPT path's hook and signed ED included). A simulator walking 20 % faster
  // (0.98-1.15 m/s) puts 73 of the 192 outside. Signed ED on the unclipped configuration (C33):
  // median -0.041 against the unclipped real walks' -0.095 to -0.002; without the heel-strike
  // ring +0.044, outside.
  TempDir dir;
  std::vector<std::string> args{"signature"};
  for (const auto& e : std::filesystem::directory_iterator(pdr::test::shared_file("datasets/iez")))
    if (e.path().extension() == ".csv") args.push_back(e.path().string());
  REQUIRE(args.size() == 15);
  args.push_back("--vs");
  for (const std::string c : {"C00", "C03", "C30", "C33"}) {
    REQUIRE(run_pdrbench(dir, {"simulate", "-c", c, "-n", "10", "--seed", "1", "-o", dir.file("sim")}).exit_code == 0);
    const std::string code = "conf-" + std::string(1, c[1]) + c[2] + c[1] + c[2];  // both IMUs: C03 -> 0303
    for (int i = 1; i <= 10; ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "sim/%s-sim1-%02d.csv", code.c_str(), i);
      args.push_back(dir.file(name));
    }
  }
  args.push_back("--by-config");
  const auto r = run_pdrbench(dir, args);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("\n0 of 200 configuration medians outside the FILES range (4 configurations)"));
  CHECK_THAT(r.out, Catch::Contains("; 1 of 1 unclipped --vs configurations inside"));
}

TEST_CASE("signature: x-io walks measured with the format's 400 Hz settings", "[shared]") {
  TempDir dir;
  const auto r = run_pdrbench(dir, {"signature", pdr::test::shared_file("datasets/xio/short_walk.csv"), "--format",
                                    "xio", "--json", dir.file("sig.json")});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto q = nlohmann::json::parse(slurp(dir.file("sig.json")))["files"]["quantities"];
  // Walking at normal speed: 1.4-1.6 m strides about 1.2 s apart, swing peaks of about 4 m/s.
  CHECK(q["stride_straight_m"]["median"].get<double>() == Approx(1.5).margin(0.1));
  CHECK(q["stride_time_median_s"]["median"].get<double>() == Approx(1.2).margin(0.1));
  CHECK(q["swing_speed_mps"]["median"].get<double>() == Approx(4.3).margin(0.5));
}

TEST_CASE("signature: a malformed file exits 2 naming it") {
  TempDir dir;
  const auto bad = dir.write("conf-3333-bad.csv", "1,2,3\n");
  const auto r = run_pdrbench(dir, {"signature", bad});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("conf-3333-bad.csv"));
}
