// End-to-end: `pdrbench stats ...` on temporary number files, exit code and JSON values.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/pdrbench_exe.hpp"
#include "tests/stats/reference_cases.hpp"

using pdr::stats::testing::p_agrees;
using pdr::test::ExeRun;
using pdr::test::TempDir;

namespace {

std::string write_numbers(const TempDir& dir, const std::string& name, const std::vector<double>& x) {
  std::ostringstream ss;
  ss.precision(17);
  for (double v : x) ss << v << "\n";
  return dir.write(name, ss.str());
}

/// `pdrbench stats ARGS...`.
ExeRun stats(const TempDir& dir, std::vector<std::string> args) {
  args.insert(args.begin(), "stats");
  return pdr::test::run_pdrbench(dir, args);
}

nlohmann::json json_of(const ExeRun& r) {
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

const nlohmann::json& reference_case(const char* group, const std::string& name) {
  for (const auto& c : pdr::stats::testing::stats_reference().at(group))
    if (c.at("name") == name) return c;
  FAIL("no case " << name << " in stats_reference.json");
  throw;  // unreachable
}

const std::vector<double> kA{1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> kB{0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

}  // namespace

TEST_CASE("stats shapiro prints n, W, p of R", "[stats_command][shared]") {
  TempDir dir;
  for (const char* name : {"normal_30", "exponential_1200", "normal_3"}) {
    const auto& c = reference_case("shapiro_wilk", name);
    const auto x = c.at("x").get<std::vector<double>>();
    const auto j = json_of(stats(dir, {"shapiro", write_numbers(dir, "x.txt", x)}));
    INFO(name);
    CHECK(j.at("n").get<std::size_t>() == x.size());
    CHECK(std::abs(j.at("W").get<double>() - c.at("W").get<double>()) <= 1e-9);
    CHECK(p_agrees(j.at("p").get<double>(), c.at("p").get<double>()));
  }
}

TEST_CASE("stats welch prints the R t.test fields", "[stats_command][shared]") {
  TempDir dir;
  const auto& c = reference_case("welch", "pair_3");
  const auto a = c.at("a").get<std::vector<double>>(), b = c.at("b").get<std::vector<double>>();
  const auto j = json_of(stats(dir, {"welch", write_numbers(dir, "a.txt", a), write_numbers(dir, "b.txt", b)}));
  CHECK(j.at("n_a").get<std::size_t>() == a.size());
  CHECK(j.at("n_b").get<std::size_t>() == b.size());
  double sum_a = 0.0;
  for (double v : a) sum_a += v;
  CHECK(std::abs(j.at("mean_a").get<double>() - sum_a / static_cast<double>(a.size())) <= 1e-15);
  CHECK(std::abs(j.at("t").get<double>() - c.at("t").get<double>()) <= 1e-9);
  CHECK(std::abs(j.at("df").get<double>() - c.at("df").get<double>()) <= 1e-9 * c.at("df").get<double>());
  CHECK(p_agrees(j.at("p").get<double>(), c.at("p").get<double>()));
  CHECK(std::abs(j.at("ci_low").get<double>() - c.at("ci_lo").get<double>()) <= 1e-8);
  CHECK(std::abs(j.at("ci_high").get<double>() - c.at("ci_hi").get<double>()) <= 1e-8);
}

// Expected values: R 4.2.2 t.test(a, b, paired = TRUE) and wilcox.test(a, b, exact = FALSE).
TEST_CASE("stats paired, wilcoxon and mannwhitney agree with R", "[stats_command]") {
  TempDir dir;
  const std::string a = write_numbers(dir, "a.txt", kA), b = write_numbers(dir, "b.txt", kB);
  const auto paired = json_of(stats(dir, {"paired", a, b}));
  CHECK(paired.at("n").get<std::size_t>() == 9);
  CHECK(std::abs(paired.at("mean_diff").get<double>() - 0.43188888888888888) <= 1e-12);
  CHECK(std::abs(paired.at("t").get<double>() - 3.0353754156485913) <= 1e-9);
  CHECK(paired.at("df").get<double>() == 8.0);
  CHECK(p_agrees(paired.at("p").get<double>(), 0.016176627434908095));
  const auto mw = json_of(stats(dir, {"mannwhitney", a, b}));
  CHECK(mw.at("n_a").get<std::size_t>() == 9);
  CHECK(mw.at("U").get<double>() == 58.0);
  CHECK(p_agrees(mw.at("p").get<double>(), 0.13291945818531886));
  // R's ?wilcox.test example: "V = 40, p-value = 0.03906" (= 20 / 512, exact; scipy the same).
  const auto w = json_of(stats(dir, {"wilcoxon", a, b}));
  CHECK(w.at("n").get<std::size_t>() == 9);
  CHECK(w.at("V").get<double>() == 40.0);
  CHECK(w.at("exact").get<bool>());
  CHECK(w.at("p").get<double>() == Approx(0.0390625).epsilon(1e-12));
}

TEST_CASE("stats reads CRLF files with blank lines", "[stats_command]") {
  TempDir dir;
  // R: shapiro.test(c(0.1, 0.4, 0.5, 2.0))
  const auto j = json_of(stats(dir, {"shapiro", dir.write("crlf.txt", "0.1\r\n\r\n 0.4\r\n0.5\r\n\n2.0\r\n")}));
  CHECK(j.at("n").get<std::size_t>() == 4);
  CHECK(std::abs(j.at("W").get<double>() - 0.80591539328110484) <= 1e-9);
  CHECK(p_agrees(j.at("p").get<double>(), 0.11325860940824167));
}

TEST_CASE("stats rejects bad input with exit 2 and a message naming file and line", "[stats_command]") {
  TempDir dir;
  const std::string good = write_numbers(dir, "good.txt", kA);
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"shapiro", dir.file("missing.txt")}, "missing.txt: cannot open file"},
      {{"shapiro", dir.write("text.txt", "1.0\n2.0\nabc\n4.0\n")}, "text.txt:3: not a number"},
      {{"shapiro", dir.write("nan.txt", "1.0\nnan\n2.0\n3.0\n")}, "nan.txt:2: value is not finite"},
      {{"welch", good, dir.write("inf.txt", "1\n2\n-inf\n")}, "inf.txt:3: value is not finite"},
      {{"shapiro", dir.write("two.txt", "1.0\n2.0\n")}, "two.txt: Shapiro-Wilk needs at least 3 values, found 2"},
      {{"shapiro", dir.write("empty.txt", "\n\n")}, "empty.txt: Shapiro-Wilk needs at least 3 values, found 0"},
      {{"shapiro", dir.write("same.txt", "4\n4\n4\n4\n")}, "same.txt: Shapiro-Wilk: all values are identical"},
      {{"welch", dir.write("one.txt", "1.5\n"), good}, "one.txt: Welch t-test needs at least 2 values"},
      {{"welch", dir.write("c1.txt", "3\n3\n"), dir.write("c2.txt", "5\n5\n5\n")}, "essentially constant"},
      {{"paired", good, dir.write("short.txt", "1\n2\n3\n")}, "as many values in"},
      {{"mannwhitney", dir.write("e.txt", ""), good}, "e.txt: Mann-Whitney U needs at least 1 value, found 0"},
      {{"mannwhitney", dir.write("t1.txt", "2\n2\n"), dir.write("t2.txt", "2\n")}, "all values are identical"},
      {{"welch", good}, "FILE_B is required"},
  };
  for (const auto& c : cases) {
    const auto r = stats(dir, c.args);
    INFO(c.args.front() << " " << c.args.back() << "\nstderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(c.message));
  }
}
