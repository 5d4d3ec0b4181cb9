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
  CHECK(find_dataset("gdin")->truth.kind == "footsteps");
  CHECK(find_dataset("gdin")->truth.align_stride == 3);
  CHECK(*find_dataset("iez")->truth.length_m == 22.1);
  CHECK(find_dataset("xio")->truth.closed_loop);
  CHECK(find_dataset("gaitmap")->imus == std::vector<int>{1, 2});
  CHECK_FALSE(find_dataset("pyshoe-vicon")->flat_floor);
  for (const auto& e : c) {
    CHECK_FALSE(e.published.empty());
    CHECK(e.origin.find("shared") == std::string::npos);  // a public origin, never a workspace path
  }
  CHECK(find_dataset("fgo")->published[0].per_file.at("imuMeasRight.csv") == 0.446);
}

TEST_CASE("The catalog is read at run time from the source tree's configs/datasets", "[experiments][catalog]") {
  const auto dirs = catalog_dirs();
  REQUIRE_FALSE(dirs.empty());
  CHECK(dirs.back() == std::string(PDR_SOURCE_DIR) + "/configs/datasets");
  CHECK(find_dataset("iez")->file == std::string(PDR_SOURCE_DIR) + "/configs/datasets/iez.yaml");
}

TEST_CASE("The catalog finds each dataset's files below the data root", "[experiments][catalog][shared]") {
  const auto root = pdr::test::shared_dir() + "/datasets";
  CHECK(find_dataset_files(*find_dataset("gdin"), root).files.size() == 13);  // not the .gcp.csv files
  CHECK(find_dataset_files(*find_dataset("pyshoe-vicon"), root).files.size() == 56);
  CHECK(find_dataset_files(*find_dataset("iez"), root).files.size() == 14);
  const auto xio = find_dataset_files(*find_dataset("xio"), root).files;
  REQUIRE(xio.size() == 2);
  CHECK(*xio[0].truth.length_m == 60.0);  // long_walk.csv listed first
  CHECK(xio[0].truth.kind == "closed_loop");
  const auto none = find_dataset_files(*find_dataset("gdin"), "/nonexistent");
  CHECK(none.files.empty());
  REQUIRE(none.problems.size() == 1);
  CHECK_THAT(none.problems[0].text, Catch::Contains("folder /nonexistent/gdin does not exist"));
  CHECK(resolve_data_root(root) == root);
}

TEST_CASE("A data root given explicitly must be a folder", "[experiments][catalog][bad_input]") {
  pdr::test::TempDir d;
  const auto file = d.write("a.csv", "1\n");
  CHECK_THROWS_WITH(resolve_data_root(file), Catch::Contains("data root " + file + " (--data-root) is not a folder"));
  CHECK_THROWS_WITH(resolve_data_root(d.file("none")), Catch::Contains("(--data-root) does not exist"));
  CHECK(resolve_data_root(d.path().string()) == d.path().string());
}

TEST_CASE("A description with an unknown key or a bad value names file and line", "[experiments][catalog]") {
  const std::string good = "name: d\ntitle: t\norigin: o\nlicence: MIT\ncitation: c\nfolder: d\nfiles: [a.csv]\nformat: fgo\n"
                           "rate: 60 # Hz\ntruth: {kind: trajectory, source: s}\n";
  CHECK(*parse_catalog_entry(good, "d.yaml").rate_hz == 60.0);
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
  CHECK_THROWS_WITH(parse_catalog_entry("name: d\nfiles: a.csv\ntruth:\n  length_m: 20 # ft\n", "d.yaml"),
                    Catch::Contains("d.yaml:4") && Catch::Contains("says ft"));
  CHECK_THROWS_WITH(parse_catalog_entry("name: d\nfiles: a.csv\nfloor: bumpy\n", "d.yaml"), Catch::Contains("d.yaml:3"));
  CHECK_THROWS_WITH(parse_catalog_entry("files: a.csv\n", "d.yaml"), Catch::Contains("missing name"));
}

TEST_CASE("A user's description: files beside it by a glob, a truth for the dataset and per file", "[experiments][catalog]") {
  const pdr::test::TempDir dir;
  dir.write("walks/a_rf.txt", "x");
  dir.write("walks/b_rf.txt", "x");
  dir.write("walks/c_lf.txt", "x");
  const auto path = dir.write("my.yaml", "name: mine\nfiles:\n  - walks/*_rf.txt\n  - {path: walks/c_lf.txt, truth: {length_m: 20}}  # m\n"
                                         "truth: {closed_loop: true}\n");
  const auto e = read_dataset_description(path);
  CHECK(e.truth.kind == "closed_loop");
  const auto found = find_dataset_files(e, "/unused");
  CHECK(found.problems.empty());
  REQUIRE(found.files.size() == 3);
  CHECK(found.files[0].path == dir.file("walks/a_rf.txt"));
  CHECK(found.files[1].path == dir.file("walks/b_rf.txt"));
  CHECK_FALSE(found.files[1].truth.length_m);
  CHECK(*found.files[2].truth.length_m == 20.0);
  CHECK(found.files[2].truth.closed_loop);  // the dataset's closed loop, the file's length
  CHECK(found.files[2].truth.kind == "closed_loop");

  pdr::datasets::Recording rec;
  apply_declared_truth(rec, found.files[2].truth);
  REQUIRE(std::holds_alternative<pdr::datasets::LengthTruth>(rec.truth));
  CHECK(std::get<pdr::datasets::LengthTruth>(rec.truth).length_m == 20.0);
  CHECK(rec.true_length_m == 20.0);
  pdr::datasets::Recording loop;
  apply_declared_truth(loop, found.files[0].truth);
  CHECK(std::holds_alternative<pdr::datasets::ClosedLoopTruth>(loop.truth));
  CHECK(truth_for_file(e, "/elsewhere/z_rf.txt").has_value());
  CHECK_FALSE(truth_for_file(e, "/elsewhere/z_xx.txt").has_value());
}

TEST_CASE("A glob matching nothing says so, a folder where a file is expected says it is a folder", "[experiments][catalog]") {
  const pdr::test::TempDir dir;
  dir.write("walks/sub/x.txt", "x");
  const auto path = dir.write("my.yaml", "name: mine\nfiles:\n  - walks/*_rf.txt\n  - walks/sub\n  - walks/gone.csv\n");
  const auto found = find_dataset_files(read_dataset_description(path), "/unused");
  REQUIRE(found.problems.size() == 3);
  CHECK(found.problems[0].line == 3);
  CHECK_THAT(found.problems[0].text, Catch::Contains("glob '*_rf.txt' matches no file in " + dir.file("walks")));
  CHECK(found.problems[1].line == 4);
  CHECK_THAT(found.problems[1].text, Catch::Contains(dir.file("walks/sub") + " is a folder, not a file"));
  CHECK_THAT(found.problems[2].text, Catch::Contains("does not exist"));
  CHECK_THROWS_WITH(read_dataset_description(dir.file("walks")), Catch::Contains("is a folder"));
}

TEST_CASE("Catalog folders given with --catalog come first and must exist", "[experiments][catalog]") {
  const pdr::test::TempDir dir;
  dir.write("w.csv", "x");
  dir.write("cat/mine.yaml", "name: mine\nfiles: ../w.csv\ntruth: {length_m: 20}  # m\n");
  set_catalog_dirs({dir.file("cat")});
  CHECK(catalog_dirs().front() == dir.file("cat"));
  REQUIRE(find_dataset("mine") != nullptr);
  CHECK(find_dataset_files(*find_dataset("mine"), "/unused").files.size() == 1);
  CHECK(find_dataset("iez") != nullptr);  // the shipped ones after it
  set_catalog_dirs({dir.file("nothing-here")});
  CHECK_THROWS_WITH(dataset_catalog(), Catch::Contains("nothing-here") && Catch::Contains("does not exist (from --catalog)"));
  set_catalog_dirs({});
  CHECK(find_dataset("mine") == nullptr);
}
