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
}

}  // namespace ssl
