#include "datasets/formats/truth_file.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "datasets/input_error.hpp"

using namespace pdr::datasets;
namespace fs = std::filesystem;

namespace {
std::string scratch(const std::string& name, const std::string& text) {
  const auto path = (fs::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}
Column named(const char* n) { return Column{n, 0, 1.0}; }
}  // namespace

TEST_CASE("Truth file: a trajectory in ms and mm comes out in s and m on the IMU's clock", "[datasets][truth_file]") {
  TruthFileSpec s;
  s.delimiter = ';';
  s.time = named("time_ms");
  s.time_scale_s = 1e-3;
  s.time_offset_s = -0.5;  // the capture system started 0.5 s after the IMU's clock
  s.position = {named("X"), named("Y"), named("Z")};
  s.position_scale_m = 1e-3;
  s.frame = "room, z up";
  const auto path = scratch("pdr_truth_mm.csv", "note;time_ms;X;Y;Z\na;1000;1500;-20;3\nb;1010;1510;-20;3\n");
  const auto g = read_truth_file(path, s, 0);
  const auto& t = std::get<TrajectoryTruth>(g);
  REQUIRE(t.pos_m.size() == 2);
  CHECK(t.t_s == std::vector<double>{0.5, 1.01 - 0.5});
  CHECK(t.pos_m[0].x() == Approx(1.5));
  CHECK(t.pos_m[1].x() == Approx(1.51));
  CHECK(t.pos_m[0].y() == Approx(-0.02));
  CHECK(t.frame == "room, z up");
  CHECK_FALSE(t.per_imu_sample);
  fs::remove(path);
}

TEST_CASE("Truth file: without a time column one row per IMU sample, else a clear error", "[datasets][truth_file]") {
  TruthFileSpec s;
  s.header = false;
  s.position = {Column{"", 1, 1.0}, Column{"", 2, -1.0}, Column{"", 3, 1.0}};  // y mirrored by its sign
  const auto path = scratch("pdr_truth_rows.csv", "1,2,3\n4,5,6\n7,8,9\n");
  const auto g = read_truth_file(path, s, 3);
  const auto& t = std::get<TrajectoryTruth>(g);
  CHECK(t.per_imu_sample);
  CHECK(t.pos_m[2] == pdr::engine::Vec3(7, -8, 9));
  CHECK_THROWS_WITH(read_truth_file(path, s, 4), Catch::Contains("pdr_truth_rows.csv") &&
                                                     Catch::Contains("one row per IMU sample: 3 rows for 4 samples"));
  fs::remove(path);
}

TEST_CASE("Truth file: footsteps by stride number, z left out as 0", "[datasets][truth_file]") {
  TruthFileSpec s;
  s.kind = TruthFileKind::kFootsteps;
  s.stride = named("n");
  s.position = {named("x"), named("y"), Column{}};
  const auto path = scratch("pdr_truth_steps.csv", "n,x,y\n0,0,0\n1,0.7,0.1\n2,1.4,0.0\n");
  const auto g = read_truth_file(path, s, 0);
  const auto& f = std::get<FootstepTruth>(g);
  CHECK(f.stride == std::vector<int>{0, 1, 2});
  CHECK(f.pos_m[1] == pdr::engine::Vec3(0.7, 0.1, 0.0));
  const auto gap = scratch("pdr_truth_gap.csv", "n,x,y\n0,0,0\n2,1.4,0.0\n");
  CHECK_THROWS_WITH(read_truth_file(gap, s, 0),
                    Catch::Contains("pdr_truth_gap.csv:3") && Catch::Contains("consecutive"));
  fs::remove(path);
  fs::remove(gap);
}

TEST_CASE("Truth file: bad input names file and line", "[datasets][truth_file][bad_input]") {
  TruthFileSpec s;
  s.time = named("t");
  s.position = {named("x"), named("y"), named("z")};
  const auto missing = scratch("pdr_truth_nocol.csv", "t,x,y\n0,0,0\n");
  CHECK_THROWS_WITH(read_truth_file(missing, s, 0), Catch::Contains("pdr_truth_nocol.csv:1: header lacks column 'z'"));
  const auto nan = scratch("pdr_truth_nan.csv", "t,x,y,z\n0,0,0,0\n0.01,nan,0,0\n");
  CHECK_THROWS_WITH(read_truth_file(nan, s, 0), Catch::Contains("pdr_truth_nan.csv:3"));
  const auto back = scratch("pdr_truth_back.csv", "t,x,y,z\n0,0,0,0\n0,1,0,0\n");
  CHECK_THROWS_WITH(read_truth_file(back, s, 0), Catch::Contains("pdr_truth_back.csv:3: truth times must increase"));
  const auto short_row = scratch("pdr_truth_short.csv", "t,x,y,z\n0,0,0\n");
  CHECK_THROWS_WITH(read_truth_file(short_row, s, 0), Catch::Contains("pdr_truth_short.csv:2: row has 3 fields"));
  const auto one = scratch("pdr_truth_one.csv", "t,x,y,z\n0,0,0,0\n");
  CHECK_THROWS_WITH(read_truth_file(one, s, 0), Catch::Contains("at least 2 rows"));
  CHECK_THROWS_AS(read_truth_file((fs::temp_directory_path() / "pdr_truth_absent.csv").string(), s, 0), InputError);
  for (const auto& p : {missing, nan, back, short_row, one}) fs::remove(p);
  TruthFileSpec named_spec;
  named_spec.pattern = "{name}_gt_{imu}.csv";
  CHECK(truth_file_path(named_spec, "/d/walk_01.txt", 2) == "/d/walk_01_gt_2.csv");
}
