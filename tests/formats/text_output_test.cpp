#include "ssltool/formats/text_output.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST_CASE("TextOutput::memory keeps what was written", "[formats][text_output]") {
  TextOutput out = TextOutput::memory();
  out.write("a,b\n");
  out.write(std::string(100000, 'x'));  // past the buffer size: memory keeps it all
  out.commit();
  CHECK(out.text().size() == 4 + 100000);
  CHECK_FALSE(out.toStdout());
}

TEST_CASE("TextOutput::fileOrStdout takes - for stdout and any other path for a file", "[formats][text_output]") {
  const test::TempDir temp("file_or_stdout");
  const fs::path& dir = temp.path();
  CHECK(TextOutput::fileOrStdout("-").toStdout());
  TextOutput out = TextOutput::fileOrStdout((dir / "x.txt").string());
  CHECK_FALSE(out.toStdout());
  out.write("bytes\r\n");
  out.commit();
  CHECK(test::readFile(dir / "x.txt") == "bytes\r\n");  // as written: no newline translation
}

TEST_CASE("TextOutput::file names - a file, not stdout", "[formats][text_output]") {
  const test::TempDir temp("dash_file");
  const fs::path& dir = temp.path();
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  {
    TextOutput out = TextOutput::file("-");
    CHECK_FALSE(out.toStdout());
    out.write("t\n");
    out.commit();
  }
  fs::current_path(cwd);
  CHECK(test::readFile(dir / "-") == "t\n");
}

TEST_CASE("TextOutput::file refuses a missing folder, naming the path", "[formats][text_output]") {
  const test::TempDir temp("missing_folder");
  const fs::path& dir = temp.path();
  const std::string path = (dir / "no" / "out.csv").string();
  CHECK_THROWS_WITH(TextOutput::file(path), path + ": cannot create file: No such file or directory");
}

TEST_CASE("TextOutput::file leaves the old file when the commit fails", "[formats][text_output]") {
  const test::TempDir temp("failed_commit");
  const fs::path& dir = temp.path();
  const fs::path sub = dir / "sub";
  fs::create_directories(sub);
  TextOutput out = TextOutput::file((sub / "out.csv").string());
  out.write("half");
  fs::remove_all(sub);  // the temporary goes with it: the rename into place fails
  CHECK_THROWS_AS(out.commit(), std::runtime_error);
  CHECK_FALSE(fs::exists(sub / "out.csv"));
  CHECK(entries(dir) == 0);
}

}  // namespace ssl
