#include "ssltool/core/atomic_file.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace fs = std::filesystem;

TEST_CASE("AtomicFile appears whole on commit", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file");
  const fs::path& dir = tmp.path();
  const fs::path target = dir / "out.csv";
  {
    AtomicFile file(target.string());
    file.write("x,y\n");
    CHECK_FALSE(fs::exists(target));  // nothing at the destination before commit
    file.write("1,2\n");
    file.commit();
  }
  CHECK(test::readFile(target) == "x,y\n1,2\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);  // no temporary left
}

TEST_CASE("a failed run leaves no file and keeps the old one", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file");
  const fs::path& dir = tmp.path();
  const fs::path target = dir / "report.json";
  try {
    AtomicFile file(target.string());
    file.write("{\"half\": ");
    throw std::runtime_error("bad input found half-way");
  } catch (const std::runtime_error&) {
  }
  CHECK_FALSE(fs::exists(target));
  CHECK(fs::is_empty(dir));

  writeFileAtomic(target.string(), "old");
  {
    AtomicFile file(target.string());
    file.write("new but abandoned");
  }
  CHECK(test::readFile(target) == "old");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

TEST_CASE("AtomicFile reports a missing directory", "[core][atomic_file]") {
  CHECK_THROWS_WITH(AtomicFile("/nonexistent-dir/x.txt"), Catch::Contains("/nonexistent-dir/x.txt: cannot create file"));
}

TEST_CASE("a symbolic link stays a link: the file it names is replaced", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file_link");
  const fs::path& dir = tmp.path();
  fs::create_directory(dir / "real");
  writeFileAtomic((dir / "real" / "data.json").string(), "old");
  fs::create_symlink(dir / "real" / "data.json", dir / "link.json");
  writeFileAtomic((dir / "link.json").string(), "new");
  CHECK(fs::is_symlink(dir / "link.json"));
  CHECK(test::readFile(dir / "real" / "data.json") == "new");
  // No temporary left beside the link or beside its target.
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
  CHECK(std::distance(fs::directory_iterator(dir / "real"), fs::directory_iterator()) == 1);
  // A link to nothing is refused, and stays as it was.
  fs::create_symlink(dir / "nowhere" / "x", dir / "dangling");
  CHECK_THROWS_WITH(writeFileAtomic((dir / "dangling").string(), "x"), Catch::Contains("resolves to no file"));
  CHECK(fs::is_symlink(dir / "dangling"));
}

TEST_CASE("a FIFO or a device is written through, never replaced", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file_fifo");
  const fs::path fifo = tmp.path() / "pipe";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // The reader another program would be; opening for writing waits for it, as a shell's `>` does.
  std::future<std::string> read = std::async(std::launch::async, [&] { return test::readFile(fifo); });
  {
    AtomicFile file(fifo.string());
    CHECK(file.writesThrough());
    file.write("through ");
    file.write("the pipe");
    file.commit();
  }
  CHECK(read.get() == "through the pipe");
  CHECK(fs::is_fifo(fifo));
  CHECK(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()) == 1);

  writeFileAtomic("/dev/null", "discarded");
  CHECK(fs::is_character_file("/dev/null"));
  // A full device is a failure, not a silent loss.
  if (fs::is_character_file("/dev/full")) {
    CHECK_THROWS_WITH(writeFileAtomic("/dev/full", std::string(1 << 16, 'x')), Catch::Contains("write failed"));
  }
}

TEST_CASE("a directory as the destination is refused and left alone", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file_dir");
  fs::create_directory(tmp.path() / "out");
  CHECK_THROWS_WITH(writeFileAtomic((tmp.path() / "out").string(), "x"), Catch::Contains("not a regular file"));
  CHECK(fs::is_directory(tmp.path() / "out"));
  CHECK(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()) == 1);
}

}  // namespace ssl
