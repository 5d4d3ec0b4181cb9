#include "reports/atomic_file.hpp"

#include <catch2/catch.hpp>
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
