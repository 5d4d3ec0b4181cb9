// End-to-end: `pdrbench run` on bad sweep configs, bad output folders, bad walks inside a sweep
// and interrupted sweeps (the table of docs/usage/bad-input.md). Bad configs exit 2 with
// "file:line: problem" before any work; a walk the filter cannot use is recorded as failed with
// its reason while the sweep goes on; an interrupted run leaves complete files or none.
#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "tests/support/pdrbench_exe.hpp"
#include "tests/support/prototype_file.hpp"
#include "tests/support/shared_data.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using pdr::test::ExeRun;
using pdr::test::kRestC00;
using pdr::test::prototype_text;
using pdr::test::run_pdrbench;
using pdr::test::TempDir;

namespace {

/// A folder of prototype walks in C00 for a `kind: real` dataset: three at rest (valid walks of
/// zero length), one never at rest, one with no gravity (all-zero accelerometer), one too short to align.
/// Every file below `dir` whose name holds ".tmp" (a temporary output that survived).
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) out.push_back(e.path().string());
  return out;
}

std::string write_walks(const TempDir& d) {
  d.write("walks/conf-0000-rest-a.csv", prototype_text(400, kRestC00));
  d.write("walks/conf-0000-rest-b.csv", prototype_text(450, kRestC00));
  d.write("walks/conf-0000-rest-c.csv", prototype_text(500, kRestC00));
  d.write("walks/conf-0000-spin.csv", prototype_text(400, pdr::test::kSpinningC00));
  d.write("walks/conf-0000-dead.csv", prototype_text(400, pdr::test::kNoForce));
  d.write("walks/conf-0000-brief.csv", prototype_text(120, kRestC00));
  return d.file("walks");
}

/// The valid config of these tests, with `replace` -> `with` applied (line numbers below refer
/// to this text: line 3 path, 5 the algorithm id, 7 the threshold, 8 configurations, 10 alpha).
std::string config_text(const std::string& walks, const std::string& replace = "", const std::string& with = "") {
  std::string s =
      "datasets:\n"       // 1
      "  - kind: real\n"  // 2
      "    path: " +
      walks +
      "\n"                                          // 3
      "algorithms:\n"                               // 4
      "  - id: 9IEZ\n"                              // 5
      "    parameters:\n"                           // 6
      "      stance.gyro_threshold: 0.6 # rad/s\n"  // 7
      "configurations: [C00]\n"                     // 8
      "statistics:\n"                               // 9
      "  alpha: 0.05\n";                            // 10
  if (!replace.empty()) {
    const auto at = s.find(replace);
    REQUIRE(at != std::string::npos);
    s.replace(at, replace.size(), with);
  }
  return s;
}

void require_config_error(const TempDir& d, const std::string& text, std::size_t line, const std::string& problem) {
  const auto cfg = d.write("sweep.yaml", text);
  const auto r = run_pdrbench(d, {"run", cfg, "--out", d.file("out"), "--threads", "1"});
  INFO("config:\n" << text << "stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: " + cfg + ":" + std::to_string(line) + ": ") && Contains(problem));
  CHECK(!fs::exists(d.file("out")));  // refused before any work or output
}

}  // namespace

TEST_CASE("sweep config: unknown keys name file:line", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  require_config_error(d, config_text(walks, "  - id: 9IEZ\n", "  - id: 9IEZ\n    smoothing: 3\n"), 6,
                       "unknown key 'smoothing' in an algorithm entry");
  require_config_error(d, config_text(walks, "statistics:", "statistic:"), 9, "unknown key 'statistic'");
}

TEST_CASE("sweep config: wrong types name file:line", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  require_config_error(d, config_text(walks, "alpha: 0.05", "alpha: many"), 10, "alpha: cannot read 'many'");
  require_config_error(d, config_text(walks, "configurations: [C00]", "configurations: {C00: 1}"), 8,
                       "configurations must be a list");
  require_config_error(d, config_text(walks, "0.6 # rad/s", "[0.6] # rad/s"), 7, "needs one value");
  // Found by fuzz_sweep_config: a list as a key threw yaml-cpp's bad conversion without file:line.
  require_config_error(d, config_text(walks, "statistics:", "[statistics]: 1\nstatistics:"), 9,
                       "a key must be a single value");
  require_config_error(d, config_text(walks, "      stance.", "      [stance]: 1\n      stance."), 7,
                       "a parameter name must be a single value");
}

TEST_CASE("sweep config: unknown algorithm ids and configuration codes", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  require_config_error(d, config_text(walks, "id: 9IEZ", "id: 12IEZ"), 5,
                       "unknown algorithm '12IEZ' (registered: 9IEZ");
  require_config_error(d, config_text(walks, "[C00]", "[C00, C44]"), 8, "unknown configuration 'C44'");
}

TEST_CASE("sweep config: a missing data folder names file:line", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  require_config_error(d, config_text(walks + "/missing"), 3, "data folder " + walks + "/missing does not exist");
}

TEST_CASE("sweep config: invalid values name file:line", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  require_config_error(d, config_text(walks, "0.6 # rad/s", "-0.6 # rad/s"), 7, "must not be negative");
  require_config_error(d, config_text(walks, "alpha: 0.05", "alpha: 1.5"), 10, "alpha must lie in (0, 1)");
  require_config_error(d, config_text(walks, "alpha: 0.05", "alpha: 0"), 10, "alpha must lie in (0, 1)");
  require_config_error(d, config_text(walks, "0.6 # rad/s", "0.6 # deg/s"), 7,
                       "is given in rad/s, but the comment says deg/s");
  require_config_error(d, config_text(walks, "algorithms:", "algorithms: [\n"), 6,
                       "not valid YAML");  // where the parser notices
}

TEST_CASE("an unwritable --out is refused before any work starts", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  const auto cfg = d.write("sweep.yaml", config_text(walks));
  const auto blocker = d.write("plain-file", "not a folder\n");
  const auto r = run_pdrbench(d, {"run", cfg, "--out", blocker + "/out", "--threads", "1"});
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: output folder " + blocker + "/out cannot be created"));
  CHECK_THAT(r.err, !Contains("walk runs"));  // the summary of a sweep that ran
  CHECK(r.out.empty());
}

TEST_CASE("walks the filter cannot use are recorded as failed with their reason, the sweep goes on", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  const auto cfg = d.write("sweep.yaml", config_text(walks));
  const auto r = run_pdrbench(d, {"run", cfg, "--out", d.file("out"), "--threads", "1"});
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Contains("6 walk runs") && Contains("3 failed (excluded from statistics)"));
  const auto j = nlohmann::json::parse(pdr::test::slurp(d.file("out/results.json")));
  CHECK(j["failed_walks"] == 3);
  std::map<std::string, std::string> failure;
  for (const auto& w : j["walks"])
    failure[w["walk"].get<std::string>()] = w["failure"].is_null() ? "" : w["failure"].get<std::string>();
  CHECK(failure.at("conf-0000-rest-a.csv#imu1").empty());
  CHECK_THAT(failure.at("conf-0000-spin.csv#imu1"), Contains("no zero-velocity update"));
  CHECK_THAT(failure.at("conf-0000-dead.csv#imu1"), Contains("no gravity in the accelerometer"));
  CHECK_THAT(failure.at("conf-0000-brief.csv#imu1"), Contains("too few samples: 120"));
  REQUIRE(j["cells"].size() == 1);
  const auto& cell = j["cells"][0];
  CHECK(cell["n_walks"] == 6);
  CHECK(cell["n_failed"] == 3);
  CHECK(cell["EP"]["n_valid"] == 3);  // the statistics use the three valid walks only
}

TEST_CASE("a malformed file in a sweep's data folder stops the sweep naming file:line", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  const auto bad =
      d.write("walks/conf-0000-typo.csv", prototype_text(10, kRestC00) + "100,0,0,16384,0,0,0,0,0,1638x,0,0,0\n");
  const auto cfg = d.write("sweep.yaml", config_text(walks));
  const auto r = run_pdrbench(d, {"run", cfg, "--out", d.file("out"), "--threads", "1"});
  INFO("stderr: " << r.err);
  REQUIRE(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: " + bad + ":11: ") && Contains("'1638x'"));
  CHECK(!fs::exists(d.file("out/results.json")));
}

TEST_CASE("timestamps going back in a sweep's walk: a warning, an error with run --strict-time", "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  const auto back = [](std::size_t k) -> std::int64_t {
    return static_cast<std::int64_t>(10 * k) - (k >= 300 ? 50 : 0);
  };
  const auto f = d.write("walks/conf-0000-back.csv", prototype_text(
                                                         400, [](std::size_t) { return kRestC00; }, back));
  const auto cfg = d.write("sweep.yaml", config_text(walks));
  const auto warned = run_pdrbench(d, {"run", cfg, "--out", d.file("out"), "--threads", "1"});
  INFO("stderr: " << warned.err);
  CHECK(warned.exit_code == 0);
  CHECK_THAT(warned.err, Contains("pdrbench: warning: " + f + ":301: timestamp goes back by 0.04 s"));
  const auto strict = run_pdrbench(d, {"run", cfg, "--out", d.file("out2"), "--threads", "1", "--strict-time"});
  INFO("stderr: " << strict.err);
  REQUIRE(strict.signal == 0);
  CHECK(strict.exit_code == 2);
  CHECK_THAT(strict.err, Contains("pdrbench: error: " + f + ":301: timestamp goes back by 0.04 s"));
  CHECK(!fs::exists(d.file("out2/results.json")));
}

namespace {
/// Starts a sweep long enough to be interrupted, sends `sig` once it is under way, and checks
/// that the output folder holds complete files or none.
void check_interrupted(int sig) {
  TempDir d;
  const auto cfg = d.write("big.yaml",
                           "datasets:\n  - kind: simulated\n    walks: 30\n    imus: [1, 2]\n"
                           "algorithms:\n  - id: 9IEZ\n  - id: 9IEZ+MAD\n  - id: 15IEZ+ZARU\n  - id: 15IEZ+ZARU+MAD\n"
                           "configurations: all\n");
  const auto out = d.file("out");
  const pid_t pid = pdr::test::spawn_pdrbench(d, {"run", cfg, "--out", out, "--threads", "1"});
  // Once the output folder exists the config is read and the sweep is running.
  for (int i = 0; i < 600 && !fs::exists(out); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(pid, sig);
  const ExeRun r = pdr::test::wait_pdrbench(d, pid);
  INFO("stderr: " << r.err);
  // 3840 walk runs on one thread take several seconds (about 500 runs/s): the signal, 0.3 s after
  // the sweep started, must end it. A run that ignored the signal would finish with exit 0.
  REQUIRE(r.signal == sig);
  std::size_t files = 0;
  if (fs::exists(out))
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      const auto name = e.path().filename().string();
      INFO("left in the output folder: " << name);
      CHECK(name.find(".tmp") == std::string::npos);
      CHECK(name.find(".pdrbench-probe") == std::string::npos);
      if (name == "results.json") CHECK_NOTHROW(nlohmann::json::parse(pdr::test::slurp(e.path().string())));
      ++files;
    }
  CHECK(files == 0);  // interrupted in the sweep: nothing was written yet
}
}  // namespace

TEST_CASE("an interrupted sweep (SIGINT) leaves no half-written result file", "[bad_input]") {
  check_interrupted(SIGINT);
}

TEST_CASE("a terminated sweep (SIGTERM) leaves no half-written result file", "[bad_input]") {
  check_interrupted(SIGTERM);
}

TEST_CASE("walk --trajectory naming a folder or an unwritable path is exit 2, nothing left behind", "[bad_input]") {
  TempDir d;
  const auto f = d.write("conf-0000-still.csv", prototype_text(400, kRestC00));
  fs::create_directories(d.file("traj.csv"));
  const auto r = run_pdrbench(d, {"walk", f, "--trajectory", d.file("traj.csv")});
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: cannot write " + d.file("traj.csv") + ": it is a folder"));
  CHECK(r.out.empty());  // no result printed beside a trajectory not written
  CHECK(temporaries(d.path()).empty());
  CHECK(fs::is_empty(d.file("traj.csv")));
  const auto missing = d.file("no/such/folder/traj.csv");
  const auto m = run_pdrbench(d, {"walk", f, "--trajectory", missing});
  CHECK(m.exit_code == 2);
  CHECK_THAT(m.err, Contains("cannot write " + missing + ": cannot create " + missing + ".tmp.") &&
                        Contains("No such file or directory"));
  CHECK(temporaries(d.path()).empty());
}

TEST_CASE("a sweep output that cannot be written is exit 2 naming it, no output and no temporary survives",
          "[bad_input]") {
  TempDir d;
  const auto walks = write_walks(d);
  const auto cfg = d.write("sweep.yaml", config_text(walks));
  fs::create_directories(d.file("out/tables.md"));  // a folder where a file must go
  const auto r = run_pdrbench(d, {"run", cfg, "--out", d.file("out"), "--threads", "1"});
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: cannot write " + d.file("out/tables.md") + ": it is a folder"));
  CHECK(!fs::exists(d.file("out/results.json")));  // all the outputs or none
  CHECK(!fs::exists(d.file("out/walks.csv")));
  CHECK(temporaries(d.path()).empty());
}

TEST_CASE("walk --imu 2 on a one-IMU recording is exit 2, not a run of IMU 1", "[bad_input][shared]") {
  TempDir d;
  const auto mat = pdr::test::shared_file("datasets/pyshoe-vicon/2017-11-22-11-22-03.mat");
  const auto r = run_pdrbench(d, {"walk", mat, "--imu", "2"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains(mat + ": IMU 2 was asked for, but a pyshoe-vicon recording holds one IMU"));
  CHECK(r.out.empty());
  const auto gdin = pdr::test::shared_file("datasets/gdin/SensorConnectData_31.csv");
  const auto g = run_pdrbench(d, {"walk", gdin, "--format", "gdin", "--imu", "2"});
  CHECK(g.exit_code == 2);
  CHECK_THAT(g.err, Contains(gdin + ": IMU 2 was asked for, but a gdin (layout A) recording holds one IMU"));
  // A prototype file holds two: IMU 2 runs and says so.
  const auto f = d.write("conf-0000-still.csv", prototype_text(400, kRestC00));
  const auto two = run_pdrbench(d, {"walk", f, "--imu", "2"});
  CHECK(two.exit_code == 0);
  CHECK(nlohmann::json::parse(two.out)["imu"] == 2);
}

TEST_CASE("datasets --data-root naming a file or nothing is exit 2", "[bad_input]") {
  TempDir d;
  const auto file = d.write("a.csv", "1\n");
  const auto r = run_pdrbench(d, {"datasets", "--data-root", file});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: data root " + file + " (--data-root) is not a folder"));
  CHECK(r.out.empty());
  const auto none = run_pdrbench(d, {"datasets", "--data-root", d.file("none")});
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.err, Contains("(--data-root) does not exist"));
}

TEST_CASE("a truncated MAT trial is exit 2 naming the byte and variable, in walk and in bench", "[bad_input][shared]") {
  TempDir d;
  const auto text = pdr::test::slurp(pdr::test::shared_file("datasets/pyshoe-vicon/2017-11-22-11-22-03.mat"));
  const auto cut = d.write("trials/cut.mat", text.substr(0, text.size() * 6 / 10));
  const auto r = run_pdrbench(d, {"walk", cut});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pdrbench: error: " + cut +
                             ": truncated at byte 468072 inside variable 'imu' (it ends at byte 571648)"));
  CHECK(r.out.empty());
  const auto b = run_pdrbench(d, {"bench", cut, "--algorithm", "9IEZ", "--seconds", "0.01"});
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Contains("truncated at byte 468072 inside variable 'imu'"));
}
