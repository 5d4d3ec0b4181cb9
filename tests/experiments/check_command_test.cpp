// End to end: the CI gate passes on the unchanged paper sweep and fails on a degraded detector.
#include <catch2/catch.hpp>
#include <fstream>

#include "support/pdrbench_exe.hpp"

using pdr::test::run_pdrbench;
using pdr::test::TempDir;

namespace {
const std::string kBaseline = std::string(PDR_SOURCE_DIR) + "/reports/baselines/paper.json";
const std::string kPaper = std::string(PDR_SOURCE_DIR) + "/configs/paper.yaml";
}  // namespace

TEST_CASE("check: the paper sweep matches its committed baseline") {
  TempDir dir;
  REQUIRE(run_pdrbench(dir, {"run", kPaper, "--out", dir.file("run")}).exit_code == 0);
  const auto r = run_pdrbench(dir, {"check", dir.file("run/results.json"), "--baseline", kBaseline});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("32 cell means compared") && Catch::Contains(", 0 significantly worse"));
}

TEST_CASE("check: a degraded stance detector or ZUPT fails the gate") {
  // Halving stance.gyro_threshold (0.6 -> 0.3 rad/s) drops the slow stance roll the simulated
  // foot shares with the real one (on real walks it triples |ED|); a ZUPT 30 times less trusted
  // (ekf.sigma_zupt 0.01 -> 0.3 m/s) loses the zero-velocity fix. The gate must catch both.
  const std::string parameters = GENERATE(as<std::string>{}, "{stance.gyro_threshold: 0.3}}  # rad/s",
                                          "{ekf.sigma_zupt: 0.3}}  # m/s");
  TempDir dir;
  std::string text = pdr::test::slurp(kPaper);
  const std::string from = "{label: 9IEZ, id: 9IEZ}";
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), "{label: 9IEZ, id: 9IEZ, parameters: " + parameters);
  const auto cfg = dir.write("degraded.yaml", text);
  REQUIRE(run_pdrbench(dir, {"run", cfg, "--out", dir.file("run")}).exit_code == 0);
  const auto r = run_pdrbench(dir, {"check", dir.file("run"), "--baseline", kBaseline});
  INFO(parameters << "\n" << r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("WORSE      9IEZ               C33  EP"));
}

TEST_CASE("check: bad input exits 2") {
  TempDir dir;
  const auto junk = dir.write("junk.json", "{\"schema_version\": 99}");
  CHECK(run_pdrbench(dir, {"check", junk, "--baseline", kBaseline}).exit_code == 2);
  CHECK(run_pdrbench(dir, {"check", dir.file("none.json"), "--baseline", kBaseline}).exit_code == 2);
  CHECK(run_pdrbench(dir, {"check", kBaseline, "--baseline", kBaseline, "--alpha", "2"}).exit_code == 2);
}
