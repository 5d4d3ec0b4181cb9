#include "experiments/dataset_catalog.hpp"

#include <catch2/catch.hpp>

#include "datasets/input_error.hpp"
#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using namespace pdr::experiments;

TEST_CASE("The catalog holds the six datasets, each with its ground truth and the owners' figures", "[experiments][catalog]") {
  const auto& c = dataset_catalog();
  std::vector<std::string> names;
  for (const auto& e : c) names.push_back(e.name);
  CHECK(names == std::vector<std::string>{"fgo", "gaitmap", "gdin", "iez", "pyshoe-vicon", "xio"});
  CHECK(find_dataset("gdin")->truth_kind == "footsteps");
  CHECK(find_dataset("gdin")->align_stride == 3);
  CHECK(*find_dataset("iez")->true_length_m == 22.1);
  CHECK(find_dataset("xio")->closed_loop);
  CHECK(find_dataset("gaitmap")->imus == std::vector<int>{1, 2});
  for (const auto& e : c) {
    CHECK_FALSE(e.published.empty());
    CHECK(e.origin.find("shared") == std::string::npos);  // a public origin, never a workspace path
  }
  CHECK(find_dataset("fgo")->published[0].per_file.at("imuMeasRight.csv") == 0.446);
}

TEST_CASE("The catalog finds each dataset's files below the data root", "[experiments][catalog][shared]") {
  const auto root = pdr::test::shared_dir() + "/datasets";
  CHECK(find_dataset_files(*find_dataset("gdin"), root).size() == 13);  // not the .gcp.csv files
  CHECK(find_dataset_files(*find_dataset("pyshoe-vicon"), root).size() == 56);
  CHECK(find_dataset_files(*find_dataset("iez"), root).size() == 14);
  const auto xio = find_dataset_files(*find_dataset("xio"), root);
  REQUIRE(xio.size() == 2);
  CHECK(*xio[0].true_length_m == 60.0);  // long_walk.csv sorts first
  CHECK(find_dataset_files(*find_dataset("gdin"), "/nonexistent").empty());
  CHECK(resolve_data_root(root) == root);
}

TEST_CASE("A data root given explicitly must be a folder", "[experiments][catalog][bad_input]") {
  pdr::test::TempDir d;
  const auto file = d.write("a.csv", "1\n");
  CHECK_THROWS_WITH(resolve_data_root(file), Catch::Contains("data root " + file + " (--data-root) is not a folder"));
  CHECK_THROWS_WITH(resolve_data_root(d.file("none")), Catch::Contains("(--data-root) does not exist"));
  CHECK(resolve_data_root(d.path().string()) == d.path().string());
}

TEST_CASE("A catalog entry with an unknown key or a bad value names file and line", "[experiments][catalog]") {
  const std::string good = "name: d\ntitle: t\norigin: o\nlicence: MIT\ncitation: c\nfolder: d\nfiles: [a.csv]\nformat: fgo\n"
                           "rate: 60 # Hz\nground_truth: {kind: trajectory, source: s}\n";
  CHECK(parse_catalog_entry(good, "d.yaml").rate_hz == 60.0);
  CHECK_THROWS_WITH(parse_catalog_entry(good + "colour: red\n", "d.yaml"),
                    Catch::Contains("d.yaml:11") && Catch::Contains("unknown key 'colour'"));
  std::string bad_kind = good;
  bad_kind.replace(bad_kind.find("trajectory"), 10, "laser");
  CHECK_THROWS_WITH(parse_catalog_entry(bad_kind, "d.yaml"), Catch::Contains("d.yaml:10") && Catch::Contains("laser"));
  std::string bad_unit = good;
  bad_unit.replace(bad_unit.find("# Hz"), 4, "# kHz");
  CHECK_THROWS_WITH(parse_catalog_entry(bad_unit, "d.yaml"), Catch::Contains("d.yaml:9"));
  CHECK_THROWS_WITH(parse_catalog_entry(good + "published: [{metric: m, method: x, source: y}]\n", "d.yaml"),
                    Catch::Contains("either value or per_file"));
}
