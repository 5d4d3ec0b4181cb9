// docs/adding-an-algorithm.md shows its template in full: the code block after the marker is
// docs/adding-an-algorithm/my_filter.cpp line for line (test_algorithm_template compiles that
// file and runs the shared battery on it), so the page cannot show code that does not build.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("the page's template is the file the template test compiles", "[docs]") {
  const std::filesystem::path root{PDR_SOURCE_DIR};
  const auto page = read(root / "docs/adding-an-algorithm.md");
  const auto file = read(root / "docs/adding-an-algorithm/my_filter.cpp");
  REQUIRE_FALSE(file.empty());
  const std::string marker = "<!-- template: adding-an-algorithm/my_filter.cpp -->\n```cpp\n";
  const auto begin = page.find(marker);
  INFO("docs/adding-an-algorithm.md must show docs/adding-an-algorithm/my_filter.cpp after the marker " << marker);
  REQUIRE(begin != std::string::npos);
  const auto code = begin + marker.size();
  const auto end = page.find("```\n", code);
  REQUIRE(end != std::string::npos);
  CHECK(page.substr(code, end - code) == file);
}
