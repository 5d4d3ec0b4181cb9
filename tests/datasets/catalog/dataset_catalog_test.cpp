#include "datasets/catalog/dataset_catalog.hpp"

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "datasets/input_error.hpp"
#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using namespace pdr::experiments;

TEST_CASE("The catalog holds the six datasets, each with its ground truth and the owners' figures",
          "[experiments][catalog]") {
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
  const std::string good =
      "name: d\ntitle: t\norigin: o\nlicence: MIT\ncitation: c\nfolder: d\nfiles: [a.csv]\nformat: fgo\n"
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
  CHECK_THROWS_WITH(parse_catalog_entry("name: d\nfiles: a.csv\nfloor: bumpy\n", "d.yaml"),
                    Catch::Contains("d.yaml:3"));
  CHECK_THROWS_WITH(parse_catalog_entry("files: a.csv\n", "d.yaml"), Catch::Contains("missing name"));
}

TEST_CASE("A user's description: files beside it by a glob, a truth for the dataset and per file",
          "[experiments][catalog]") {
  const pdr::test::TempDir dir;
  dir.write("walks/a_rf.txt", "x");
  dir.write("walks/b_rf.txt", "x");
  dir.write("walks/c_lf.txt", "x");
  const auto path =
      dir.write("my.yaml",
                "name: mine\nfiles:\n  - walks/*_rf.txt\n  - {path: walks/c_lf.txt, truth: {length_m: 20}}  # m\n"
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

TEST_CASE("A glob matching nothing says so, a folder where a file is expected says it is a folder",
          "[experiments][catalog]") {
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
  CHECK_THROWS_WITH(dataset_catalog(),
                    Catch::Contains("nothing-here") && Catch::Contains("does not exist (from --catalog)"));
  set_catalog_dirs({});
  CHECK(find_dataset("mine") == nullptr);
}

namespace {

const std::string kAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";  // SHA-256 of "abc"

/// A user's folder: walks/a.csv ("abc") and walks/b.csv, described with their checksums.
struct ChecksummedFolder {
  pdr::test::TempDir dir;
  std::string description;
  ChecksummedFolder() {
    dir.write("walks/a.csv", "abc");
    dir.write("walks/b.csv", "0123456789");
    const auto draft = dir.write("my.yaml", "name: mine\nfiles: walks/*.csv\n");
    const auto sums = compute_checksums(read_dataset_description(draft), "/unused");
    description = dir.write("my.yaml", "name: mine\nfiles: walks/*.csv\n" + checksums_yaml(sums, "test"));
  }
  DatasetCheck verify() const { return verify_dataset_files(read_dataset_description(description), "/unused"); }
};

FileState state_of(const DatasetCheck& c, const std::string& file) {
  for (const auto& f : c.files)
    if (f.file == file) return f.state;
  FAIL("no line for " << file);
  return FileState::ok;
}

}  // namespace

TEST_CASE("Checksums and url: parsed, each malformed entry named by file and line", "[experiments][catalog]") {
  const std::string head = "name: d\nurl: https://example.org/d\nfiles: a.csv\nchecksums:\n";
  const auto e = parse_catalog_entry(head + "  - {file: a.csv, bytes: 3, sha256: " + kAbc +
                                         "}\n"
                                         "  - {file: sub/b.csv, bytes: 0, sha256: " +
                                         std::string(64, 'E') + "}\n",
                                     "d.yaml");
  CHECK(e.url == "https://example.org/d");
  REQUIRE(e.checksums.size() == 2);
  CHECK(e.checksums[0].file == "a.csv");
  CHECK(e.checksums[0].bytes == 3);
  CHECK(e.checksums[0].line == 5);
  CHECK(e.checksums[1].sha256 == std::string(64, 'e'));  // compared in lower case
  const auto bad = [&](const std::string& entry) { return parse_catalog_entry(head + entry, "d.yaml"); };
  CHECK_THROWS_WITH(bad("  - {file: a.csv, bytes: 3, sha256: " + kAbc.substr(1) + "}\n"),
                    Catch::Contains("d.yaml:5") && Catch::Contains("64 hex digits, got 63"));
  CHECK_THROWS_WITH(bad("  - {file: a.csv, bytes: -3, sha256: " + kAbc + "}\n"),
                    Catch::Contains("d.yaml:5") && Catch::Contains("must not be negative"));
  CHECK_THROWS_WITH(
      bad("  - {file: a.csv, bytes: 3, sha256: " + kAbc + "}\n  - {file: ./a.csv, bytes: 3, sha256: " + kAbc + "}\n"),
      Catch::Contains("d.yaml:6") && Catch::Contains("a.csv twice (first at line 5)"));
  CHECK_THROWS_WITH(bad("  - {file: a.csv, bytes: 3, sha: " + kAbc + "}\n"),
                    Catch::Contains("d.yaml:5") && Catch::Contains("'sha'"));
  CHECK_THROWS_WITH(bad("  - {file: a.csv, bytes: 3}\n"),
                    Catch::Contains("d.yaml:5") && Catch::Contains("needs sha256"));
  CHECK_THROWS_WITH(bad("  - {file: ../a.csv, bytes: 3, sha256: " + kAbc + "}\n"),
                    Catch::Contains("d.yaml:5") && Catch::Contains("no .."));
  CHECK_THROWS_WITH(bad("  - {file: '*.csv', bytes: 3, sha256: " + kAbc + "}\n"), Catch::Contains("no glob"));
  CHECK_THROWS_WITH(bad("  []\n"), Catch::Contains("d.yaml:5") && Catch::Contains("non-empty list"));
  CHECK_THROWS_WITH(parse_catalog_entry("name: d\nfiles: a.csv\nurl: github.com/x/y\n", "d.yaml"),
                    Catch::Contains("d.yaml:3") && Catch::Contains("https://"));
}

TEST_CASE("Verify: ok, one byte changed, truncated, grown, deleted, a folder, and a file not listed",
          "[experiments][catalog]") {
  const ChecksummedFolder f;
  const auto fresh = f.verify();
  CHECK(fresh.has_checksums);
  CHECK(fresh.ok());
  REQUIRE(fresh.files.size() == 2);
  CHECK(fresh.files[0].state == FileState::ok);
  CHECK(fresh.bytes_hashed == 13);

  f.dir.write("walks/a.csv", "abd");  // same size, one byte other
  auto c = f.verify();
  CHECK(state_of(c, "walks/a.csv") == FileState::changed);
  CHECK_THAT(c.files[0].detail, Catch::Contains("listed " + kAbc));
  CHECK_FALSE(c.ok());
  f.dir.write("walks/a.csv", "ab");
  CHECK(state_of(f.verify(), "walks/a.csv") == FileState::truncated);
  f.dir.write("walks/a.csv", "abcd");
  CHECK(state_of(f.verify(), "walks/a.csv") == FileState::changed);
  f.dir.write("walks/a.csv", "abc");
  CHECK(f.verify().ok());

  std::filesystem::remove(f.dir.file("walks/b.csv"));
  c = f.verify();
  CHECK(state_of(c, "walks/b.csv") == FileState::missing);
  CHECK_FALSE(c.ok());
  f.dir.write("walks/b.csv/inside", "x");  // a folder where the file is listed
  CHECK(state_of(f.verify(), "walks/b.csv") == FileState::not_a_file);
  std::filesystem::remove_all(f.dir.file("walks/b.csv"));
  f.dir.write("walks/b.csv", "0123456789");

  f.dir.write("walks/c.csv", "new");
  c = f.verify();
  CHECK(state_of(c, "walks/c.csv") == FileState::not_listed);
  CHECK(c.files.back().line == 2);  // the files: pattern that found it
  CHECK(c.ok());                    // said, but only the listed files decide
}

TEST_CASE("Verify: a description without checksums is not ok", "[experiments][catalog]") {
  const pdr::test::TempDir dir;
  dir.write("a.csv", "abc");
  const auto c =
      verify_dataset_files(read_dataset_description(dir.write("my.yaml", "name: mine\nfiles: a.csv\n")), "/unused");
  CHECK_FALSE(c.has_checksums);
  CHECK_FALSE(c.ok());
  REQUIRE(c.files.size() == 1);
  CHECK(c.files[0].state == FileState::not_listed);
}

TEST_CASE("Verify: a file without read permission is unreadable, not missing and not a crash",
          "[experiments][catalog][bad_input]") {
  const ChecksummedFolder f;
  namespace fs = std::filesystem;
  fs::permissions(f.dir.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                    fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(f.dir.file("walks/a.csv"), fs::perms::none);
  // Root reads any file: the check runs in a child that gives up root for nobody (65534).
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(10);
    const auto c = f.verify();
    const bool a_unreadable = c.files.size() == 2 && c.files[0].state == FileState::unreadable &&
                              c.files[0].detail.find("Permission denied") != std::string::npos;
    const bool b_ok = c.files.size() == 2 && c.files[1].state == FileState::ok;
    ::_exit(a_unreadable && b_ok ? 0 : 11);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  fs::permissions(f.dir.file("walks/a.csv"), fs::perms::owner_read | fs::perms::owner_write);
}

TEST_CASE("Every shipped description names its public origin and verifies against the local copy",
          "[experiments][catalog][shared]") {
  const auto root = pdr::test::shared_dir() + "/datasets";
  for (const auto& e : dataset_catalog()) {
    INFO(e.name);
    CHECK(e.url.rfind("https://", 0) == 0);
    REQUIRE_FALSE(e.checksums.empty());
    const auto c = verify_dataset_files(e, root);
    for (const auto& file : c.files) {
      INFO(file.file << ": " << to_string(file.state) << " " << file.detail);
      CHECK(file.state == FileState::ok);  // and none found but not listed
    }
    CHECK(c.ok());
  }
}

TEST_CASE("A truth file's description: unknown keys, units and kinds named by file and line",
          "[experiments][catalog][bad_input]") {
  const auto parse = [](const std::string& truth) {
    return parse_catalog_entry("name: mine\nformat: si\nfiles: \"*.csv\"\ntruth:\n" + truth, "/d/mine.yaml", "/d");
  };
  const auto ok = parse(
      "  kind: trajectory\n  file: {path: \"{name}_gt.csv\", columns: {t: 1, x: 2, y: 3, z: 4}, time_unit: ms, "
      "position_unit: cm, header: false}\n");
  REQUIRE(ok.truth.file);
  CHECK(ok.truth.file->time_scale_s == 1e-3);
  CHECK(ok.truth.file->position_scale_m == 1e-2);
  CHECK(ok.truth.file->position[2].number == 4);
  CHECK_THROWS_WITH(parse("  kind: closed_loop\n  file: {path: a.csv, columns: {x: 1, y: 2, z: 3}}\n"),
                    Catch::Contains("/d/mine.yaml:6") && Catch::Contains("needs kind: trajectory or kind: footsteps"));
  CHECK_THROWS_WITH(parse("  kind: trajectory\n  file: {path: a.csv, columns: {x: 1, y: 2, z: 3}, units: mm}\n"),
                    Catch::Contains("/d/mine.yaml:6") && Catch::Contains("units"));
  CHECK_THROWS_WITH(
      parse("  kind: trajectory\n  file: {path: a.csv, columns: {x: 1, y: 2, z: 3}, position_unit: ft}\n"),
      Catch::Contains("unknown unit 'ft' (m, cm, mm)"));
  CHECK_THROWS_WITH(parse("  kind: footsteps\n  file: {path: a.csv, columns: {x: 1, y: 2}}\n"),
                    Catch::Contains("needs stride"));
  CHECK_THROWS_WITH(parse("  kind: trajectory\n  file: {path: a.csv, columns: {x: 1, y: 2, z: 3}, time_unit: s}\n"),
                    Catch::Contains("time_unit without a time column"));
  CHECK_THROWS_WITH(parse("  kind: trajectory\n  file: {path: sub/a.csv, columns: {x: 1, y: 2, z: 3}}\n"),
                    Catch::Contains("a file name beside each recording"));
}
