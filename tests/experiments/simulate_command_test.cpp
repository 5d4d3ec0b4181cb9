// End to end: pdrbench simulate writes walks every loader reads, with their truth beside them,
// and the same seed gives the same bytes.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/pdrbench_exe.hpp"

using pdr::test::run_pdrbench;
using pdr::test::slurp;
using pdr::test::TempDir;

TEST_CASE("simulate: named prototype files with their truth, read back by walk") {
  TempDir dir;
  const auto r =
      run_pdrbench(dir, {"simulate", "--config", "C30", "--walks", "2", "--seed", "7", "--out", dir.file("sim")});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  for (const std::string n : {"01", "02"}) {
    const std::string csv = dir.file("sim/conf-3030-sim7-" + n + ".csv");
    REQUIRE(std::filesystem::exists(csv));
    const auto truth = nlohmann::json::parse(slurp(csv + ".truth.json"));
    CHECK(truth["config"] == "C30");
    CHECK(truth["true_length_m"].get<double>() == Approx(22.1));
    // A closed walk: the true path starts and ends at the same point.
    for (std::size_t i = 0; i < 3; ++i)
      CHECK(truth["end_m"][i].get<double>() == Approx(truth["start_m"][i].get<double>()).margin(1e-6));
    const auto w = run_pdrbench(dir, {"walk", csv, "--imu", "2"});
    INFO(w.err);
    REQUIRE(w.exit_code == 0);
    const auto j = nlohmann::json::parse(w.out);
    CHECK(j["config"] == "C30");                 // from the file name
    CHECK(j["clipped"]["gyro"].get<int>() > 0);  // +-250 deg/s clips the toe-off, as on the real walks
    CHECK(std::abs(j["ED"].get<double>()) < 0.5);
  }
}

TEST_CASE("simulate: the same seed gives identical files, another seed another walk") {
  TempDir dir;
  for (const std::string s : {"a", "b"})
    REQUIRE(run_pdrbench(dir, {"simulate", "-c", "C33", "-n", "1", "--seed", "3", "-o", dir.file(s)}).exit_code == 0);
  REQUIRE(run_pdrbench(dir, {"simulate", "-c", "C33", "-n", "1", "--seed", "4", "-o", dir.file("c")}).exit_code == 0);
  const auto a = slurp(dir.file("a/conf-3333-sim3-01.csv")), b = slurp(dir.file("b/conf-3333-sim3-01.csv"));
  CHECK(!a.empty());
  CHECK(a == b);
  CHECK(a != slurp(dir.file("c/conf-3333-sim4-01.csv")));
}

TEST_CASE("simulate: bad arguments exit 2 with a message") {
  TempDir dir;
  const auto r = run_pdrbench(dir, {"simulate", "--config", "C44", "--out", dir.file("x")});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("C44"));
  CHECK(run_pdrbench(dir, {"simulate", "--config", "C33", "--regime", "fast", "--out", dir.file("x")}).exit_code == 2);
}
