// Tests of the bounded whole-text read (core/text_file.hpp): bytes as they are, a directory
// refused, and a cap that stops a read, of a regular file and of a device alike.
#include "ssltool/core/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/temp_dir.hpp"

namespace ssl {

TEST_CASE("readTextFile reads a file up to its cap, ends included", "[core][text_file]") {
  const test::TempDir temp("text_file");
  const std::string path = (temp.path() / "in.txt").string();
  const std::string bytes("a\r\nb\0c", 6);
  std::ofstream(path, std::ios::binary) << bytes;
  CHECK(readTextFile(path, "f: ") == bytes);
  CHECK(readTextFile(path, "f: ", 6) == bytes);  // exactly the cap
  CHECK_THROWS_WITH(readTextFile(path, "f: ", 5),
                    "f: larger than the cap of 5 bytes on a whole-text input (docs/bounds.md)");
}

TEST_CASE("readTextFile refuses a directory and names a missing file's reason", "[core][text_file]") {
  const test::TempDir temp("text_file_dir");
  CHECK_THROWS_AS(readTextFile(temp.path().string(), "--params d: "), InputError);
  CHECK_THROWS_WITH(readTextFile(temp.path().string(), "--params d: "), "--params d: cannot read the file: it is a directory");
  CHECK_THROWS_WITH(readTextFile((temp.path() / "none").string(), "x: "), "x: cannot read the file: No such file or directory");
}

TEST_CASE("a device without end is read up to the cap, then refused", "[core][text_file]") {
  // /dev/zero never ends: the read stops past the cap (1 MiB here, 256 MiB by default).
  CHECK_THROWS_WITH(readTextFile("/dev/zero", "--input /dev/zero: ", std::size_t{1} << 20),
                    "--input /dev/zero: larger than the cap of 1 MiB on a whole-text input (docs/bounds.md)");
  std::istringstream in(std::string(10, 'x'));
  CHECK_THROWS_WITH(readStreamText(in, "-: ", 9), "-: larger than the cap of 9 bytes on a whole-text input (docs/bounds.md)");
  std::istringstream exact(std::string(9, 'x'));
  CHECK(readStreamText(exact, "-: ", 9) == std::string(9, 'x'));
}

}  // namespace ssl
