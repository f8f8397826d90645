#include "ssltool/formats/text_input.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {

TEST_CASE("readTextInput returns a file's bytes as they are", "[formats][text_input]") {
  const test::TempDir temp("text_input");
  const std::filesystem::path& dir = temp.path();
  const std::string path = (dir / "in.csv").string();
  const std::string bytes("t,x\r\n0,1\n\0,\xff", 12);
  std::ofstream(path, std::ios::binary) << bytes;
  CHECK(readTextInput("--input", path) == bytes);
}

TEST_CASE("readTextInput names the option and the path of a file it cannot read", "[formats][text_input]") {
  const test::TempDir temp("text_input_missing");
  const std::filesystem::path& dir = temp.path();
  const std::string path = (dir / "none.json").string();
  CHECK_THROWS_AS(readTextInput("--calib", path), InputError);
  CHECK_THROWS_WITH(readTextInput("--calib", path), "--calib " + path + ": cannot read the file: No such file or directory");
  // A directory is refused, not read as empty.
  CHECK_THROWS_AS(readTextInput("--state", dir.string()), InputError);
  CHECK_THROWS_WITH(readTextInput("--state", dir.string()), "--state " + dir.string() + ": cannot read the file: it is a directory");
}

TEST_CASE("InputStream reads a file a chunk at a time to its end", "[formats][text_input]") {
  const test::TempDir temp("input_stream");
  const std::string path = (temp.path() / "in.txt").string();
  std::ofstream(path, std::ios::binary) << "abcdefghij";
  InputStream in("--input", path);
  CHECK(in.source() == "--input " + path);
  char chunk[4];
  std::string read;
  for (std::size_t n = in.read(chunk, sizeof chunk); n > 0; n = in.read(chunk, sizeof chunk)) {
    CHECK(n <= sizeof chunk);
    read.append(chunk, n);
  }
  CHECK(read == "abcdefghij");
  CHECK(in.read(chunk, sizeof chunk) == 0);  // and stays at the end
}

TEST_CASE("readTextInput refuses a directory and stops past its cap", "[formats][text_input][bounds]") {
  const test::TempDir temp("text_input_bounds");
  const std::string dir = temp.path().string();
  CHECK_THROWS_WITH(readTextInput("--input", dir), "--input " + dir + ": cannot read the file: it is a directory");
  const std::string path = (temp.path() / "big.jsonl").string();
  std::ofstream(path, std::ios::binary) << std::string(2048, 'x');
  CHECK(readTextInput("--input", path, 2048).size() == 2048);
  CHECK_THROWS_WITH(readTextInput("--input", path, 2047),
                    "--input " + path + ": larger than the cap of 2047 bytes on a whole-text input (docs/bounds.md)");
  // A device without end stops at the cap (a small one here; 256 MiB by default).
  CHECK_THROWS_WITH(readTextInput("--state", "/dev/zero", 4096),
                    "--state /dev/zero: larger than the cap of 4096 bytes on a whole-text input (docs/bounds.md)");
}

}  // namespace ssl
