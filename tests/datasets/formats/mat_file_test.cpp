// datasets/mat_file: libmatio reads back what libmatio wrote, and refuses each bad variable
// with an InputError naming the file and the variable.
#include "datasets/formats/mat_file.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "datasets/input_error.hpp"
#include "tests/support/mat_writer.hpp"
#include "tests/support/pdrbench_exe.hpp"

using namespace pdr::datasets;
using Catch::Matchers::Contains;
using pdr::test::MatVar;

namespace {
std::string write(const pdr::test::TempDir& dir, const std::vector<MatVar>& vars) {
  const std::string path = dir.write("t.mat", "");
  pdr::test::write_mat(path, vars);
  return path;
}
}  // namespace

TEST_CASE("mat_file reads matrices row-major, integer vectors, scalars and strings", "[datasets][mat]") {
  pdr::test::TempDir dir;
  // 2 x 3 matrix [[1, 2, 3], [4, 5, 6]], stored column-major.
  const auto path = write(dir, {{"m", 2, 3, std::vector<double>{1, 4, 2, 5, 3, 6}},
                                {"zv", 1, 4, std::vector<std::int64_t>{0, 1, 7, -2}},
                                {"z32", 4, 1, std::vector<std::int32_t>{3, 0, 1, 1}},
                                {"g", 1, 1, std::vector<double>{0.020000000000000004}},
                                {"s", 1, 4, std::string("shoe")}});
  const MatFile f(path);
  const auto m = f.read_matrix("m", 2, 3);
  CHECK(m.rows == 2);
  CHECK(m.cols == 3);
  CHECK(m(0, 2) == 3.0);
  CHECK(m(1, 0) == 4.0);
  CHECK(f.read_integer_vector("zv") == std::vector<std::int64_t>{0, 1, 7, -2});
  CHECK(f.read_integer_vector("z32", 4) == std::vector<std::int64_t>{3, 0, 1, 1});
  CHECK(f.read_scalar("g") == 0.020000000000000004);
  CHECK(f.read_string("s") == "shoe");
  CHECK(f.has("m"));
  CHECK_FALSE(f.has("nope"));
}

TEST_CASE("mat_file names the file and variable for every bad input", "[datasets][mat][bad_input]") {
  pdr::test::TempDir dir;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto path = write(dir, {{"m", 2, 3, std::vector<double>{1, 4, 2, 5, 3, 6}},
                                {"bad", 1, 2, std::vector<double>{1.0, nan}},
                                {"zv", 1, 4, std::vector<std::int64_t>{0, 1, 1, 0}},
                                {"s", 1, 2, std::string("ab")}});
  const MatFile f(path);
  const auto fails = [&](auto&& call, const std::string& what) {
    try {
      call();
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == path);
      CHECK_THAT(e.what(), Contains(what));
    }
  };
  fails([&] { f.read_matrix("missing"); }, "variable 'missing' is missing");
  fails([&] { f.read_matrix("m", std::nullopt, 6); }, "variable 'm' is 2 x 3, expected N x 6");
  fails([&] { f.read_matrix("bad"); }, "variable 'bad' has a non-finite value at row 1, column 2");
  fails([&] { f.read_matrix("zv"); }, "variable 'zv' is int64, expected double");
  fails([&] { f.read_integer_vector("m"); }, "variable 'm' is 2 x 3, expected a vector");
  fails([&] { f.read_integer_vector("zv", 5); }, "variable 'zv' has 4 values, expected 5");
  fails([&] { f.read_integer_vector("s"); }, "variable 's' is char, expected an integer type");
  fails([&] { f.read_scalar("m"); }, "variable 'm' is 2 x 3, expected a scalar");
  fails([&] { f.read_string("m"); }, "variable 'm' is double, expected a character array");
}

TEST_CASE("mat_file refuses a missing file and a file that is not MAT", "[datasets][mat][bad_input]") {
  pdr::test::TempDir dir;
  CHECK_THROWS_WITH(MatFile((dir.path() / "none.mat").string()), Contains("none.mat: cannot open"));
  const auto text = dir.write("text.mat", "t,ax,ay,az\n0,1,2,3\n");
  CHECK_THROWS_WITH(MatFile(text),
                    Contains("text.mat: not a MAT v5 file: 19 bytes, shorter than the 128-byte MAT v5 header"));
}
