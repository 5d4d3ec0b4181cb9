#include "datasets/formats/loader.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "datasets/formats/csv_text.hpp"
#include "datasets/input_error.hpp"
#include "support/shared_data.hpp"

using namespace pdr::datasets;
using pdr::test::shared_file;

using Names = std::vector<std::string>;

TEST_CASE("formats_matching names the formats whose columns the header holds", "[datasets][loader][shared]") {
  CHECK(formats_matching("1000,1,2,3\n") == Names{"iez"});  // numbers: the prototype's headerless file
  CHECK(formats_matching("note,gz,gy,gx,az,ay,ax,t\n0,0,0,0,0,0,0,0\n") == Names{"si"});  // any order, extra columns
  CHECK(formats_matching("t,ax,ay,az,gx,gy\n") == Names{});                               // one column short
  CHECK(formats_matching("") == Names{});
  CHECK(formats_matching("t,ax,ay,az,gx,gy,gz,time_index,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n") ==
        Names{"si", "fgo"});
  for (const auto& [file, name] : {std::pair{"datasets/xio/short_walk.csv", "xio"},
                                   {"datasets/gdin/SensorConnectData_31.csv", "gdin"},
                                   {"datasets/gaitmap/imu_sample.csv", "gaitmap"},
                                   {"datasets/fgo/imuMeasLeft.csv", "fgo"},
                                   {"datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv", "iez"}}) {
    INFO(file);
    CHECK(formats_matching(read_text_file(shared_file(file))) == Names{name});
  }
}

namespace {
std::string scratch_csv(const std::string& name, const std::string& text) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST_CASE("Loading without a format takes the one that fits, and names none or several", "[datasets][loader][shared]") {
  const auto gaitmap = load_with_format(shared_file("datasets/gaitmap/imu_sample.csv"));
  CHECK(gaitmap.format.name == "gaitmap");
  CHECK(std::holds_alternative<TrajectoryTruth>(gaitmap.recording.truth));  // its truth as with the format named
  const auto none = scratch_csv("pdr_loader_none.csv", "a,b,c\n1,2,3\n");
  CHECK_THROWS_WITH(load_with_format(none), Catch::Contains("pdr_loader_none.csv:1") &&
                                                Catch::Contains("no --format: the header fits none of the formats"));
  const auto both =
      scratch_csv("pdr_loader_both.csv", "t,ax,ay,az,gx,gy,gz,time_index,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z\n" +
                                             std::string(14 * 2 - 1, '0'));
  CHECK_THROWS_WITH(load_with_format(both), Catch::Contains("no --format: the header fits formats si, fgo; name one"));
  std::filesystem::remove(none);
  std::filesystem::remove(both);
}

TEST_CASE("A foot by name where the format knows its feet", "[datasets][loader][shared]") {
  LoadOptions o;
  o.foot = "right";
  const auto right = load_with_format(shared_file("datasets/gaitmap/imu_sample.csv"), o);
  CHECK(right.recording.id == "imu_sample.csv#right");
  o.foot = "left";
  CHECK(load_with_format(shared_file("datasets/fgo/imuMeasLeft.csv"), o).format.name == "fgo");
  o.foot = "right";
  CHECK_THROWS_WITH(load_with_format(shared_file("datasets/fgo/imuMeasLeft.csv"), o),
                    Catch::Contains("this is imuMeasLeft.csv"));
  CHECK_THROWS_WITH(load_with_format(shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv"), o),
                    Catch::Contains("this format does not know its feet"));
  o.foot = "up";
  CHECK_THROWS_WITH(load_with_format(shared_file("datasets/gaitmap/imu_sample.csv"), o),
                    Catch::Contains("foot must be left or right"));
}

TEST_CASE("A loaded recording carries its format's facts to the run input", "[datasets][loader][shared]") {
  LoadOptions o;
  o.format = FileFormat::kXio;
  const auto xio = load_with_format(shared_file("datasets/xio/short_walk.csv"), o);
  CHECK(xio.recording.facts == recording_facts(xio.format));
  CHECK(run_input(xio.recording).facts.nominal_dt_s == std::optional<double>(0.0025));
  const auto iez = load_recording(shared_file("datasets/iez/conf-3333-coleta04-02-06-21-5ds_03.csv"));
  CHECK(run_input(iez).facts.nominal_dt_s == std::optional<double>(0.01));
}
