// End to end: pdrbench datasets --checksums writes the block a description takes, and --verify
// checks a copy against it (exit 0 only when every listed file is ok).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "support/pdrbench_exe.hpp"
#include "support/shared_data.hpp"

using pdr::test::run_pdrbench;
using pdr::test::TempDir;

namespace {

/// A data root with data/mine/{a,b}.csv and a catalog folder whose description of `mine` gets its
/// checksums from `datasets --checksums` (pasted as a user would).
struct UserCatalog {
  TempDir dir;
  std::vector<std::string> where;
  UserCatalog() {
    dir.write("data/mine/a.csv", "t,ax\n0,1\n");
    dir.write("data/mine/b.csv", std::string(5000, 'b'));
    const std::string head = "name: mine\nurl: https://example.org/mine\nfolder: mine\nfiles: '*.csv'\n";
    dir.write("cat/mine.yaml", head);
    where = {"--data-root", dir.file("data"), "--catalog", dir.file("cat")};
    const auto sums = run("--checksums", "mine");
    REQUIRE(sums.exit_code == 0);
    dir.write("cat/mine.yaml", head + sums.out);
  }
  pdr::test::ExeRun run(const std::string& a, const std::string& b = {}) const {
    std::vector<std::string> args{"datasets", a};
    if (!b.empty()) args.push_back(b);
    args.insert(args.end(), where.begin(), where.end());
    return run_pdrbench(dir, args);
  }
};

}  // namespace

TEST_CASE("datasets --verify: ok, changed, truncated, missing and not listed, with exit codes", "[cli][catalog]") {
  const UserCatalog c;
  auto r = c.run("--verify", "mine");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out,
             Catch::Contains("ok          mine/a.csv: 9 bytes") && Catch::Contains("mine: ok, 2 of 2 listed files ok"));
  CHECK_THAT(r.out, Catch::Contains("verify: ok: 1 datasets, 2 files ok, 0 not ok"));

  c.dir.write("data/mine/a.csv", "t,ax\n0,2\n");  // one byte other
  r = c.run("--verify", "mine");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("changed     mine/a.csv: same size, sha256 ") && Catch::Contains("mine.yaml:6)"));
  CHECK_THAT(r.out, Catch::Contains("verify: FAILED"));

  c.dir.write("data/mine/a.csv", "t,ax\n0,1\n");
  c.dir.write("data/mine/b.csv", std::string(4096, 'b'));
  r = c.run("--verify", "mine");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("truncated   mine/b.csv: 4096 of 5000 bytes"));

  std::filesystem::remove(c.dir.file("data/mine/b.csv"));
  c.dir.write("data/mine/extra.csv", "x");
  r = c.run("--verify", "mine");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("missing     mine/b.csv") && Catch::Contains("not listed  mine/extra.csv"));
  CHECK_THAT(r.out, Catch::Contains("1 files ok, 1 not ok, 1 not listed"));

  c.dir.write("data/mine/b.csv", std::string(5000, 'b'));
  r = c.run("--verify", "mine");  // an extra file is said, the listed ones decide
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("not listed  mine/extra.csv") && Catch::Contains("1 found but not listed"));
}

TEST_CASE("datasets --verify: no checksums, an unknown name and a malformed entry are exit 2",
          "[cli][catalog][bad_input]") {
  TempDir dir;
  dir.write("data/mine/a.csv", "x");
  dir.write("cat/mine.yaml", "name: mine\nfolder: mine\nfiles: a.csv\n");
  const std::vector<std::string> where{"--data-root", dir.file("data"), "--catalog", dir.file("cat")};
  auto args = std::vector<std::string>{"datasets", "--verify", "mine"};
  args.insert(args.end(), where.begin(), where.end());
  auto r = run_pdrbench(dir, args);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out, Catch::Contains("mine: not verified: " + dir.file("cat/mine.yaml") + " has no checksums"));

  args[2] = "nosuch";
  r = run_pdrbench(dir, args);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no dataset named 'nosuch'"));

  dir.write("cat/mine.yaml",
            "name: mine\nfolder: mine\nfiles: a.csv\nchecksums:\n  - {file: a.csv, bytes: 1, sha256: abc}\n");
  args[2] = "mine";
  r = run_pdrbench(dir, args);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("mine.yaml:5") && Catch::Contains("64 hex digits"));
}

TEST_CASE("datasets --verify over every shipped dataset and the local copies", "[cli][catalog][shared]") {
  TempDir dir;
  const auto r = run_pdrbench(dir, {"datasets", "--verify", "--data-root", pdr::test::shared_dir() + "/datasets"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out,
             Catch::Contains("verify: ok: 6 datasets, 103 files ok, 0 not ok, 0 not listed, 0 without checksums"));
}
