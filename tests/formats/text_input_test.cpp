#include "ssltool/formats/text_input.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/files.hpp"

namespace ssl {

TEST_CASE("readTextInput returns a file's bytes as they are", "[formats][text_input]") {
  const std::filesystem::path dir = test::freshTestDir("ssl_formats_test", "text_input");
  const std::string path = (dir / "in.csv").string();
  const std::string bytes("t,x\r\n0,1\n\0,\xff", 12);
  std::ofstream(path, std::ios::binary) << bytes;
  CHECK(readTextInput("--input", path) == bytes);
  std::filesystem::remove_all(dir);
}

TEST_CASE("readTextInput names the option and the path of a file it cannot read", "[formats][text_input]") {
  const std::filesystem::path dir = test::freshTestDir("ssl_formats_test", "text_input_missing");
  const std::string path = (dir / "none.json").string();
  CHECK_THROWS_AS(readTextInput("--calib", path), InputError);
  CHECK_THROWS_WITH(readTextInput("--calib", path), "--calib " + path + ": cannot read the file: No such file or directory");
  std::filesystem::remove_all(dir);
}

}  // namespace ssl
