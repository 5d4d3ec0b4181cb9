#include "reports/atomic_file.hpp"

#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/pdrbench_exe.hpp"

TEST_CASE("atomic files: written whole, no temporary left, unwritable folders refused") {
  pdr::test::TempDir dir;
  const auto path = dir.file("a.txt");
  pdr::reports::write_file_atomic(path, "first");
  pdr::reports::write_file_atomic(path, "second");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == "second");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
  CHECK(files == 1);
  CHECK_THROWS_AS(pdr::reports::write_file_atomic(dir.file("missing/a.txt"), "x"), std::runtime_error);
  pdr::reports::ensure_writable_dir(dir.file("new/sub"));
  CHECK(std::filesystem::is_directory(dir.file("new/sub")));
  const auto blocker = dir.write("blocker", "x");
  CHECK_THROWS_AS(pdr::reports::ensure_writable_dir(blocker + "/sub"), std::invalid_argument);
}

namespace {
std::size_t entries(const std::filesystem::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}
}  // namespace

TEST_CASE("atomic files: a failed write names the path and leaves neither target nor temporary", "[bad_input]") {
  pdr::test::TempDir dir;
  // A write the file system refuses: the file-size limit makes write() fail with EFBIG.
  struct rlimit old {};
  REQUIRE(getrlimit(RLIMIT_FSIZE, &old) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 1000;
  REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  const auto path = dir.file("big.txt");
  std::string message;
  try {
    pdr::reports::write_file_atomic(path, std::string(5000, 'x'));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  CHECK_THAT(message, Catch::Contains("cannot write " + path + ": error after 1000 of 5000 bytes: File too large"));
  CHECK(entries(dir.path()) == 0);
}

TEST_CASE("atomic files: a set is renamed only when every target can take it", "[bad_input]") {
  pdr::test::TempDir dir;
  std::filesystem::create_directories(dir.file("b.txt"));
  {
    pdr::reports::FileSet set;
    set.add(dir.file("a.txt"), "a");
    set.add(dir.file("b.txt"), "b");
    CHECK_THROWS_WITH(set.commit(), Catch::Contains("cannot write " + dir.file("b.txt") + ": it is a folder"));
  }
  CHECK(entries(dir.path()) == 1);  // the folder only: a.txt not renamed, both temporaries removed
  {
    pdr::reports::FileSet set;  // an exception between add and commit
    set.add(dir.file("c.txt"), "c");
  }
  CHECK(entries(dir.path()) == 1);
  pdr::reports::FileSet set;
  set.add(dir.file("a.txt"), "a");
  set.add(dir.file("c.txt"), "c");
  set.commit();
  CHECK(pdr::test::slurp(dir.file("c.txt")) == "c");
  CHECK(entries(dir.path()) == 3);
}
