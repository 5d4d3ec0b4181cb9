#include "datasets/file_digest.hpp"

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <string>

#include "datasets/input_error.hpp"
#include "support/pdrbench_exe.hpp"

using namespace pdr::datasets;

// FIPS 180-4's examples (NIST CSRC "Examples with Intermediate Values", SHA-256; FIPS 180-2
// appendix B.1-B.3): the one-block, the two-block 448-bit and the one million 'a' messages.
TEST_CASE("SHA-256 of the FIPS 180-4 example messages", "[datasets][digest]") {
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(sha256_hex(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_CASE("A file's SHA-256 is read in chunks and equals the digest of its bytes", "[datasets][digest]") {
  const pdr::test::TempDir dir;
  const auto million = sha256_file(dir.write("a.txt", std::string(1000000, 'a')));
  CHECK(million.bytes == 1000000);
  CHECK(million.sha256 == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // Over three chunks and a part (chunks of 1 MiB), bytes that differ across every boundary.
  std::string big(3 * 1048576 + 12345, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>((i * 7919) % 251);
  const auto d = sha256_file(dir.write("big.bin", big));
  CHECK(d.bytes == big.size());
  CHECK(d.sha256 == sha256_hex(big));
  const auto empty = sha256_file(dir.write("empty", ""));
  CHECK(empty.bytes == 0);
  CHECK(empty.sha256 == sha256_hex(""));
}

TEST_CASE("A file that cannot be read is an InputError naming it, never a crash", "[datasets][digest][bad_input]") {
  const pdr::test::TempDir dir;
  CHECK_THROWS_WITH(sha256_file(dir.file("none.csv")),
                    Catch::Contains(dir.file("none.csv")) && Catch::Contains("No such file"));
  dir.write("sub/x", "x");
  CHECK_THROWS_WITH(sha256_file(dir.file("sub")), Catch::Contains("is a folder, not a file"));
  CHECK_THROWS_AS(sha256_file(dir.file("sub")), InputError);
  REQUIRE(::mkfifo(dir.file("pipe").c_str(), 0600) == 0);  // would wait for a writer if opened blocking
  CHECK_THROWS_WITH(sha256_file(dir.file("pipe")), Catch::Contains("is not a regular file"));
}

TEST_CASE("A SHA-256 in a description is 64 hex digits", "[datasets][digest]") {
  CHECK(is_sha256_hex(sha256_hex("abc")));
  CHECK(is_sha256_hex("BA7816BF8F01CFEA414140DE5DAE2223B00361A396177A9CB410FF61F20015AD"));
  CHECK_FALSE(is_sha256_hex(sha256_hex("abc").substr(1)));
  CHECK_FALSE(is_sha256_hex(sha256_hex("abc") + "0"));
  CHECK_FALSE(is_sha256_hex("ga7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));
}
