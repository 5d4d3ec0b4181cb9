// End to end: pdrbench bench prints one JSON object whose counts are those of the recording.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::TempDir;

TEST_CASE("bench: samples, runs and rate of one algorithm on a real walk", "[experiments][bench][shared]") {
  const auto file = pdr::test::shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv");
  TempDir dir;
  const auto walk = run_pdrbench(dir, {"walk", file, "--imu", "2", "-a", "15IEZ+ZARU"});
  REQUIRE(walk.exit_code == 0);
  const auto r = run_pdrbench(dir, {"bench", file, "--imu", "2", "-a", "15IEZ+ZARU", "--seconds", "0.05"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("algorithm") == "15IEZ+ZARU");
  CHECK(j.at("samples") == nlohmann::json::parse(walk.out).at("samples"));
  CHECK(j.at("runs").get<int>() >= 1);
  const double rate = j.at("samples_per_s").get<double>();
  CHECK(std::isfinite(rate));
  CHECK(rate > 0.0);
}

TEST_CASE("bench: bad input exits 2 with a message", "[experiments][bench]") {
  TempDir dir;
  const auto missing = run_pdrbench(dir, {"bench", dir.file("none.csv")});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("none.csv"));
  const auto text = dir.write("walk.csv", "t,ax,ay,az,gx,gy,gz\n");
  const auto unknown = run_pdrbench(dir, {"bench", text, "-a", "NO-SUCH-ALGORITHM"});
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("NO-SUCH-ALGORITHM"));
  CHECK(run_pdrbench(dir, {"bench", text, "--seconds", "0"}).exit_code == 2);
  // An all-zero accelerometer: the cause is named (as walk names it), not the filter's divergence.
  std::string zeros = "t,ax,ay,az,gx,gy,gz\n";
  for (int k = 0; k < 300; ++k) zeros += std::to_string(0.01 * k) + ",0,0,0,0,0,0\n";
  const auto dead = run_pdrbench(dir, {"bench", dir.write("dead.csv", zeros), "--format", "si"});
  CHECK(dead.exit_code == 2);
  CHECK_THAT(dead.err, Catch::Contains("no gravity in the accelerometer"));
}
