// datasets/mat_layout: damaged copies of a real PyShoe VICON trial, made here from its bytes,
// are refused naming the byte and the variable; the intact trial and a compressed file made by
// the test pass.
#include "datasets/formats/mat_layout.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <random>

#include "datasets/input_error.hpp"
#include "datasets/formats/mat_file.hpp"
#include "datasets/formats/pyshoe_vicon.hpp"
#include "tests/support/mat_writer.hpp"
#include "tests/support/pdrbench_exe.hpp"
#include "tests/support/shared_data.hpp"

using namespace pdr::datasets;
using Catch::Matchers::Contains;
using Catch::Matchers::Equals;

namespace {

using Bytes = std::vector<std::uint8_t>;

// 6490 samples; its 16 variables, imu (6490 x 6 doubles) from byte 260072 to 571648.
const char* const kTrial = "datasets/pyshoe-vicon/2017-11-22-11-22-03.mat";

Bytes trial_bytes() {
  const std::string text = pdr::test::slurp(pdr::test::shared_file(kTrial));
  return Bytes(text.begin(), text.end());
}

std::string layout_error(const Bytes& b) {
  try {
    (void)check_mat_layout("t.mat", b);
  } catch (const InputError& e) {
    CHECK(e.file() == "t.mat");
    return e.problem();
  }
  FAIL("no error");
  return "";
}

std::size_t offset_of(const std::vector<MatLayoutVariable>& vars, const std::string& name) {
  for (const auto& v : vars)
    if (v.name == name) return v.offset;
  FAIL("no variable " << name);
  return 0;
}

Bytes cut(Bytes b, std::size_t size) {
  b.resize(size);
  return b;
}

}  // namespace

TEST_CASE("mat_layout lists the intact trial's variables in file order", "[datasets][mat][shared]") {
  const Bytes b = trial_bytes();
  const auto vars = check_mat_layout("t.mat", b);
  REQUIRE(vars.size() == 16);
  CHECK(vars.front().name == "zv_vicon_opt");
  CHECK(vars.back().name == "G_mbgtd_opt");
  CHECK(offset_of(vars, "imu") == 260072);
  CHECK_FALSE(vars[5].compressed);
}

TEST_CASE("mat_layout: a truncated trial names the byte and the variable it cuts",
          "[datasets][mat][bad_input][shared]") {
  const Bytes b = trial_bytes();
  REQUIRE(b.size() == 780120);
  // 60 % of the bytes: inside imu, which ends at byte 571648.
  CHECK_THAT(layout_error(cut(b, b.size() * 6 / 10)),
             Equals("truncated at byte 468072 inside variable 'imu' (it ends at byte 571648)"));
  // Inside a late variable: the ones after it would vanish under libmatio.
  CHECK_THAT(layout_error(cut(b, 700000)),
             Equals("truncated at byte 700000 inside variable 'zv_ared_opt' (it ends at byte 727856)"));
  // 8 bytes short: the last scalar's value.
  CHECK_THAT(layout_error(cut(b, b.size() - 8)),
             Equals("truncated at byte 780112 inside variable 'G_mbgtd_opt' (it ends at byte 780120)"));
  // Inside a tag, and inside the name of a variable.
  CHECK_THAT(layout_error(cut(b, 260072 + 4)),
             Contains("truncated at byte 260076: the element at byte 260072 has no complete tag"));
  CHECK_THAT(layout_error(cut(b, 260072 + 20)),
             Equals("truncated at byte 260092 inside the variable at byte 260072 (it ends at byte 571648)"));
}

TEST_CASE("mat_layout: a header claiming one more row than its data holds is refused",
          "[datasets][mat][bad_input][shared]") {
  Bytes b = trial_bytes();
  // miMATRIX: tag (8), array flags (8 + 8), dimensions tag (8), then rows and columns as int32.
  const std::size_t rows_at = 260072 + 32;
  std::int32_t rows = 0;
  std::memcpy(&rows, b.data() + rows_at, 4);
  REQUIRE(rows == 6490);
  rows = 6491;
  std::memcpy(b.data() + rows_at, &rows, 4);
  CHECK_THAT(layout_error(b),
             Equals("variable 'imu' is damaged: it is 6491 x 6 (38946 values of 8 bytes = 311568 bytes) "
                    "but its data hold 311520 bytes"));
}

TEST_CASE("mat_layout: empty, HDF5 and foreign files say what they are", "[datasets][mat][bad_input][shared]") {
  CHECK_THAT(layout_error({}), Equals("empty file (0 bytes), not a MAT file"));
  // MAT v7.3: a 512-byte text header, then an HDF5 file (here garbage after the signature).
  Bytes h5(4096, 0x5a);
  const std::string text =
      "MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Tue Apr  9 10:35:36 2019 HDF5 schema 1.00 .";
  std::memcpy(h5.data(), text.data(), text.size());
  const std::uint8_t sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  std::memcpy(h5.data() + 512, sig, 8);
  CHECK_THAT(layout_error(h5), Contains("MAT v7.3 (HDF5) is not supported"));
  h5[0] = 'X';  // the signature alone says HDF5
  CHECK_THAT(layout_error(h5), Contains("MAT v7.3 (HDF5) is not supported"));
  // A v5 header over random bytes.
  Bytes noise = cut(trial_bytes(), 128);
  std::mt19937 rng(7);
  for (int i = 0; i < 200000; ++i) noise.push_back(static_cast<std::uint8_t>(rng()));
  CHECK_THAT(layout_error(noise), Contains("the element at byte 128 has type"));
  // Short of a header, and a CSV.
  CHECK_THAT(layout_error(Bytes(100, 'M')),
             Equals("not a MAT v5 file: 100 bytes, shorter than the 128-byte MAT v5 header"));
  const std::string csv(300, '1');
  CHECK_THAT(layout_error(Bytes(csv.begin(), csv.end())),
             Equals("not a MAT v5 file: no 'IM' or 'MI' endian mark at byte 126"));
}

TEST_CASE("mat_layout checks compressed variables after inflating them", "[datasets][mat][bad_input]") {
  pdr::test::TempDir dir;
  const std::string path = dir.file("z.mat");
  pdr::test::write_mat(path, pdr::test::pyshoe_trial(300), true);
  const std::string text = pdr::test::slurp(path);
  const Bytes b(text.begin(), text.end());
  const auto vars = check_mat_layout(path, b);
  REQUIRE(vars.size() == 8);
  CHECK(vars[0].name == "imu");
  CHECK(vars[0].compressed);
  CHECK(read_pyshoe_vicon(path).samples.size() == 300);  // libmatio reads what the check passed
  // Cut inside the first variable's zlib stream, 3/4 into it.
  const std::size_t end = vars[1].offset, at = 128 + (end - 128) * 3 / 4;
  CHECK_THAT(layout_error(cut(b, at)), Contains("truncated at byte " + std::to_string(at) + " inside ") &&
                                           Contains("(compressed; it ends at byte " + std::to_string(end) + ")"));
  // A flipped byte in the middle of the stream: zlib's checksum or the layout catches it.
  Bytes flipped = b;
  flipped[(128 + 8 + end) / 2] ^= 0x10;
  CHECK_THAT(layout_error(flipped), Contains("(compressed, at byte 128) is damaged:"));
}

TEST_CASE("MatFile and the PyShoe loader refuse a truncated trial naming the file",
          "[datasets][mat][bad_input][shared]") {
  pdr::test::TempDir dir;
  const Bytes b = cut(trial_bytes(), 780120 * 6 / 10);
  const std::string path = dir.write("cut.mat", std::string(b.begin(), b.end()));
  try {
    (void)read_pyshoe_vicon(path);
    FAIL("a truncated trial was read");
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    CHECK_THAT(e.problem(), Contains("truncated at byte 468072 inside variable 'imu'"));
  }
  CHECK_THROWS_AS(MatFile(dir.write("empty.mat", "")), InputError);
}
