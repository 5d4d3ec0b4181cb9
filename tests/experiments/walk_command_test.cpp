// End-to-end: `pdrbench walk FILE --format <catalog dataset>` prints the ground_truth object and
// keeps --trajectory one unaligned row per input sample.
#include <catch2/catch.hpp>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/mat_writer.hpp"
#include "tests/support/pdrbench_exe.hpp"
#include "tests/support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::TempDir;

TEST_CASE("walk --format gaitmap prints the trajectory truth figures, --trajectory stays unaligned", "[shared]") {
  TempDir d;
  const auto imu = pdr::test::shared_file("datasets/gaitmap/imu_sample.csv");
  const auto out = d.file("t.csv");
  const auto r = run_pdrbench(
      d, {"walk", imu, "--format", "gaitmap", "--imu", "2", "--algorithm", "15IEZ+ZARU", "--trajectory", out});
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& g = j.at("ground_truth");
  CHECK(g.at("kind") == "trajectory");
  CHECK(g.at("truth_samples") == 3870);
  for (const char* k : {"ate_2d_m", "ate_3d_m", "h_err_mean_m", "max_dist_error_m"}) {
    CHECK(g.at(k).get<double>() > 0.0);
    CHECK(g.at(k).get<double>() < 1.0);  // a 40 m walk reconstructed within a metre
  }
  CHECK(g.at("ate_3d_m").get<double>() >= g.at("ate_2d_m").get<double>());
  CHECK(j.at("true_length_m").get<double>() == Approx(41.7).margin(0.1));  // the toe marker's path, not 22.1 m
  std::ifstream t(out);
  std::string line;
  std::size_t rows = 0;
  std::getline(t, line);
  CHECK(line == "t,x,y,z,q_w,q_x,q_y,q_z");
  std::getline(t, line);
  CHECK(line.rfind("0,0,0,0", 0) == 0);  // unaligned: the estimate starts at the origin
  ++rows;
  while (std::getline(t, line)) ++rows;
  CHECK(rows == 7928);
}

TEST_CASE("walk --format gdin prints the footstep figures, a missing footstep file is exit 2", "[shared]") {
  TempDir d;
  const auto r = run_pdrbench(d, {"walk", pdr::test::shared_file("datasets/gdin/SensorConnectData_31.csv"), "--format",
                                  "gdin", "--algorithm", "15IEZ+ZARU"});
  REQUIRE(r.exit_code == 0);
  const auto g = nlohmann::json::parse(r.out).at("ground_truth");
  CHECK(g.at("kind") == "footsteps");
  CHECK(g.at("strides_expected") == 33);
  CHECK(g.at("strides_matched") == 33);
  CHECK(g.at("footstep_error_mean_m").get<double>() < 1.0);  // the owners' PyShoe+LSTM: 0.3122 m
  const auto copy = d.write("SensorConnectData_31.csv",
                            "Time,d:scaledAccelX,d:scaledAccelY,d:scaledAccelZ,d:scaledGyroX,"
                            "d:scaledGyroY,d:scaledGyroZ\n0,0,0,-1,0,0,0\n");
  const auto bad = run_pdrbench(d, {"walk", copy, "--format", "gdin"});
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("SensorConnectData_31.gcp.csv does not exist"));
}

TEST_CASE("walk: D_T is --true-length, else the recording's own track, else none: EP and ED null with the reason",
          "[pyshoe]") {
  TempDir d;
  // A PyShoe trial whose VICON track runs 3 m along x, then 4 m along y: a 7 m horizontal path.
  const std::size_t n = 401;
  auto vars = pdr::test::pyshoe_trial(n);
  auto& gt = std::get<std::vector<double>>(
      std::find_if(vars.begin(), vars.end(), [](const auto& v) { return v.name == "gt"; })->values);
  for (std::size_t k = 0; k < n; ++k) {
    gt[k] = 3.0 * static_cast<double>(std::min<std::size_t>(k, 200)) / 200.0;  // x, column-major
    gt[n + k] = k > 200 ? 4.0 * static_cast<double>(k - 200) / 200.0 : 0.0;    // y
  }
  const auto mat = d.file("track.mat");
  pdr::test::write_mat(mat, vars);
  const auto length = [&](std::vector<std::string> args) {
    const auto r = run_pdrbench(d, args);
    INFO("stderr: " << r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out).at("true_length_m").get<double>();
  };
  const std::vector<std::string> walk{"walk", mat, "--format", "pyshoe-vicon", "--algorithm", "PYSHOE"};
  CHECK(length(walk) == Approx(7.0).epsilon(1e-12));
  auto given = walk;
  given.insert(given.end(), {"--true-length", "10"});
  CHECK(length(given) == 10.0);
  // Nothing known: a plain SI file has no truth.
  std::string csv = "t,ax,ay,az,gx,gy,gz\n";
  for (int k = 0; k < 100; ++k) csv += std::to_string(0.005 * k) + ",0,0,-9.8029,0,0,0\n";
  const auto r = run_pdrbench(d, {"walk", d.write("rest.csv", csv), "--format", "si", "--algorithm", "PYSHOE"});
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j.at("true_length_m").is_null());  // never a default course
  CHECK(j.at("EP").is_null());
  CHECK(j.at("ED").is_null());
  CHECK_THAT(j.at("EP_ED_missing").get<std::string>(), Catch::Contains("no walk length"));
  CHECK(j.at("ground_truth").at("from") == "none");
  // A description says the file's length: walk takes it, and says where it came from.
  const auto desc =
      d.write("mine.yaml", "name: mine\nformat: si\nfiles: rest*.csv\ntruth: {closed_loop: true, length_m: 20}  # m\n");
  const auto with = run_pdrbench(d, {"walk", d.file("rest.csv"), "--dataset", desc, "--algorithm", "PYSHOE"});
  INFO("stderr: " << with.err);
  REQUIRE(with.exit_code == 0);
  const auto k = nlohmann::json::parse(with.out);
  CHECK(k.at("true_length_m") == 20.0);
  CHECK(k.at("ground_truth").at("kind") == "length");
  CHECK(k.at("ground_truth").at("from") == "dataset description " + desc + ":4");
  CHECK(k.at("EP").get<double>() == Approx(k.at("displacement_2d_m").get<double>() / 20.0).epsilon(1e-12));
  const auto other = run_pdrbench(d, {"walk", d.write("other.csv", csv), "--dataset", desc});
  CHECK(other.exit_code == 2);
  CHECK_THAT(other.err, Catch::Contains("matches none of the files of dataset mine"));
}
