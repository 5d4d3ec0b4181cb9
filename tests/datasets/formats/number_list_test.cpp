#include "datasets/formats/number_list.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "datasets/input_error.hpp"

using pdr::datasets::InputError;
using pdr::datasets::read_number_list;

namespace {
std::string temp_file(const std::string& name, const std::string& text) {
  const auto p =
      std::filesystem::temp_directory_path() / ("pdr_number_list_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}
}  // namespace

TEST_CASE("number list: one number per line, blank lines and CRLF ignored", "[number_list]") {
  const auto path = temp_file("ok.txt", "1.5\r\n\r\n  -2e-3\n+4\n\n0x1p-2\n7");
  // from_chars without the hex flag does not read "0x1p-2": it must be an error, not 0.
  CHECK_THROWS_WITH(read_number_list(path), Catch::Contains(":6: not a number"));
  const auto good = temp_file("good.txt", "1.5\r\n\r\n  -2e-3\n+4\n\n7");
  CHECK(read_number_list(good) == std::vector<double>{1.5, -2e-3, 4.0, 7.0});
  const auto empty = temp_file("empty.txt", "\n \n");
  CHECK(read_number_list(empty).empty());
  for (const auto& p : {path, good, empty}) std::filesystem::remove(p);
}

TEST_CASE("number list: errors name file and line", "[number_list]") {
  const auto path = temp_file("bad.txt", "1\n2 3\n");
  try {
    read_number_list(path);
    FAIL("no error for two numbers on a line");
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    CHECK(e.line() == 2);
  }
  const auto inf = temp_file("inf.txt", "1\nInf\n");
  CHECK_THROWS_WITH(read_number_list(inf), Catch::Contains(":2: value is not finite"));
  CHECK_THROWS_WITH(read_number_list("/nonexistent/x.txt"), Catch::Contains("/nonexistent/x.txt: cannot open file"));
  for (const auto& p : {path, inf}) std::filesystem::remove(p);
}
