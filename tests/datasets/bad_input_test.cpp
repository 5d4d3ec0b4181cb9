// End-to-end: `pdrbench walk` on bad recordings (the table of docs/usage/bad-input.md). Bad files
// exit 2 with "file:line: problem"; data a filter cannot use exit 2 naming the file and the
// reason; nothing dies by a signal.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/pdrbench_exe.hpp"
#include "tests/support/prototype_file.hpp"

using Catch::Matchers::Contains;
using pdr::test::Counts6;
using pdr::test::ExeRun;
using pdr::test::kRestC00;
using pdr::test::prototype_text;
using pdr::test::run_pdrbench;
using pdr::test::TempDir;

namespace {

/// Exit 2 (never a signal) and "pdrbench: error: <where>: " then `problem` on stderr.
void require_input_error(const ExeRun& r, const std::string& where, const std::string& problem) {
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: " + where + ": ") && Contains(problem));
  CHECK(r.out.empty());
}

/// Rest rows with row `bad` (0-based, so line bad + 1) replaced by `line`.
std::string with_line(std::size_t n, std::size_t bad, const std::string& line) {
  const std::string good = prototype_text(n, kRestC00);
  std::string s;
  std::size_t k = 0, pos = 0;
  while (pos < good.size()) {
    const auto end = good.find('\n', pos);
    s += (k == bad ? line : good.substr(pos, end - pos)) + "\n";
    pos = end + 1;
    ++k;
  }
  return s;
}

constexpr const char* kSiHeader = "t,ax,ay,az,gx,gy,gz\n";

}  // namespace

TEST_CASE("an empty file is refused: no data rows", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-empty.csv", "");
  require_input_error(run_pdrbench(d, {"walk", f}), f, "no data rows");
  const auto g = d.write("empty_si.csv", "\r\n\n");
  require_input_error(run_pdrbench(d, {"walk", g, "--format", "si"}), g, "empty file: no header and no data rows");
}

TEST_CASE("a header without rows is refused", "[bad_input]") {
  TempDir d;
  const auto f = d.write("header.csv", kSiHeader);
  require_input_error(run_pdrbench(d, {"walk", f}), f, "header only: no data rows");
}

TEST_CASE("a row with the wrong number of columns names its line", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-short.csv", with_line(10, 4, "40,0,0,16384,0,0,0,0,0,16384,0,0"));
  require_input_error(run_pdrbench(d, {"walk", f}), f + ":5", "expected 13 columns, found 12");
  const auto g = d.write("si_long.csv", std::string(kSiHeader) + "0,0,0,9.81,0,0,0\n0.01,0,0,9.81,0,0,0,7\n");
  require_input_error(run_pdrbench(d, {"walk", g}), g + ":3", "expected 7 columns, found 8");
}

TEST_CASE("a non-numeric field names its line, column and text", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-text.csv", with_line(10, 2, "20,0,0,16384,abc,0,0,0,0,16384,0,0,0"));
  require_input_error(run_pdrbench(d, {"walk", f}), f + ":3", "'abc'");
  const auto g = d.write("si_text.csv", std::string(kSiHeader) + "0,0,0,9.81,0,0,0\n0.01,0,0,9.81,0,1.5e,0\n");
  require_input_error(run_pdrbench(d, {"walk", g}), g + ":3", "not a number for gyro y (column 'gy'): '1.5e'");
}

TEST_CASE("NaN and inf are refused as not finite", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-nan.csv", with_line(10, 6, "60,0,0,NaN,0,0,0,0,0,16384,0,0,0"));
  require_input_error(run_pdrbench(d, {"walk", f}), f + ":7", "is not finite: 'NaN'");
  const auto g = d.write("si_inf.csv", std::string(kSiHeader) + "0,0,0,9.81,0,0,0\n0.01,0,0,-inf,0,0,0\n");
  require_input_error(run_pdrbench(d, {"walk", g}), g + ":3", "is not finite: '-inf'");
}

TEST_CASE("counts outside int16 are refused", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-big.csv", with_line(10, 3, "30,0,0,16384,0,32768,0,0,0,16384,0,0,0"));
  require_input_error(run_pdrbench(d, {"walk", f}), f + ":4", "32768 is outside the int16 range of a raw count");
  const auto g = d.write("conf-0000-small.csv", with_line(10, 0, "0,-32769,0,16384,0,0,0,0,0,16384,0,0,0"));
  require_input_error(run_pdrbench(d, {"walk", g}), g + ":1", "-32769 is outside the int16 range");
}

TEST_CASE("timestamps going back or jumping: a warning with the gap, an error with --strict-time", "[bad_input]") {
  TempDir d;
  // 400 samples at rest; sample 300 is stamped 20 ms before its predecessor, sample 350 1.5 s late.
  const auto t_ms = [](std::size_t k) -> std::int64_t {
    const auto t = static_cast<std::int64_t>(10 * k);
    if (k == 300) return t - 30;
    return k >= 350 ? t + 1500 : t;
  };
  const auto f = d.write("conf-0000-time.csv", prototype_text(
                                                   400, [](std::size_t) { return kRestC00; }, t_ms));
  const auto warned = run_pdrbench(d, {"walk", f});
  INFO("stderr: " << warned.err);
  CHECK(warned.exit_code == 0);
  CHECK_THAT(warned.err,
             Contains("pdrbench: warning: " + f + ":301: timestamp goes back by 0.02 s, from 2.99 s to 2.97 s") &&
                 Contains("; 1 more such step (in all 1 back, 1 jump)"));
  require_input_error(run_pdrbench(d, {"walk", f, "--strict-time"}), f + ":301", "timestamp goes back by 0.02 s");

  const auto jump = [](std::size_t k) -> std::int64_t {
    return static_cast<std::int64_t>(10 * k) + (k >= 350 ? 1500 : 0);
  };
  const auto g = d.write("conf-0000-jump.csv", prototype_text(
                                                   400, [](std::size_t) { return kRestC00; }, jump));
  require_input_error(run_pdrbench(d, {"walk", g, "--strict-time"}), g + ":351",
                      "timestamp jumps by 1.51 s (nominal step 0.01 s), from 3.49 s to 5 s");
  // Jitter as in the real walks (every 7th step 24 ms instead of 10 ms) is neither.
  const auto jitter = [](std::size_t k) -> std::int64_t { return static_cast<std::int64_t>(10 * k + 14 * (k / 7)); };
  const auto h = d.write("conf-0000-jitter.csv", prototype_text(
                                                     400, [](std::size_t) { return kRestC00; }, jitter));
  const auto fine = run_pdrbench(d, {"walk", h, "--strict-time"});
  CHECK(fine.exit_code == 0);
  CHECK_THAT(fine.err, !Contains("timestamp"));
}

TEST_CASE("fewer samples than the alignment needs: the walk fails with that reason", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-brief.csv", prototype_text(150, kRestC00));
  const auto r = run_pdrbench(d, {"walk", f});
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err,
             Contains(f) && Contains("9IEZ failed: too few samples: 150, the alignment needs 200 at rest plus one"));
}

TEST_CASE("a walk that is never stationary fails: no zero-velocity update", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-spin.csv", prototype_text(400, pdr::test::kSpinningC00));
  for (const char* algorithm : {"9IEZ", "15IEZ+ZARU+MAD"}) {
    const auto r = run_pdrbench(d, {"walk", f, "--algorithm", algorithm});
    INFO(algorithm << " stderr: " << r.err);
    REQUIRE(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(f) && Contains("failed: no zero-velocity update"));
  }
}

TEST_CASE("an all-zero accelerometer fails naming the cause: no gravity", "[bad_input]") {
  TempDir d;
  // Zero specific force: the alignment's roll atan(0 / 0) would be NaN and the state go
  // non-finite at sample 1; the walk fails with the cause before any filter runs.
  const auto f = d.write("conf-0000-dead.csv", prototype_text(400, pdr::test::kNoForce));
  const auto r = run_pdrbench(d, {"walk", f});
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(
      r.err,
      Contains(f) && Contains("9IEZ failed: no gravity in the accelerometer: |f| is at most 0 m/s^2 in every sample"));
}

TEST_CASE("a walk that never moves is a valid walk of zero length", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-still.csv", prototype_text(400, kRestC00));
  const auto r = run_pdrbench(d, {"walk", f});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["stationary_samples"].get<std::size_t>() == 400);
  CHECK(j["updates"].get<std::size_t>() == 399);  // every sample after the first
  CHECK(j["distance_m"].get<double>() < 1e-9);    // exact rest: no specific force beyond g
  CHECK(j["EP"].get<double>() < 1e-9);            // eq. (30): ends where it started
  CHECK(j["ED"].get<double>() == Approx(1.0));    // eq. (31): (D_T - 0) / D_T
}
