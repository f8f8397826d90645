#include "ssltool/core/atomic_file.hpp"

#include <sys/stat.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <future>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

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

namespace {
std::size_t temporariesIn(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    n += entry.path().filename().string().find(".tmp.") != std::string::npos ? 1 : 0;
  }
  return n;
}
}  // namespace

TEST_CASE("the registry lists each live temporary, and removeLiveTemporaries unlinks them", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file_registry");
  const std::size_t before = liveTemporaryCount();  // 0 unless another test leaks one
  {
    AtomicFile a((tmp.path() / "a.txt").string());
    AtomicFile b((tmp.path() / "b.txt").string());
    CHECK(liveTemporaryCount() == before + 2);
    CHECK(temporariesIn(tmp.path()) == 2);
    removeLiveTemporaries();  // what the signal handler does before the process dies
    CHECK(temporariesIn(tmp.path()) == 0);
    a.write("x");
  }
  CHECK(liveTemporaryCount() == before);  // released by the destructors
  {
    AtomicFile c((tmp.path() / "c.txt").string());
    c.write("c");
    c.commit();
    CHECK(liveTemporaryCount() == before);  // released on commit
    removeLiveTemporaries();
  }
  CHECK(test::readFile(tmp.path() / "c.txt") == "c");  // a committed file is not the registry's
  // A device written through has no temporary to list.
  AtomicFile null("/dev/null");
  CHECK(liveTemporaryCount() == before);
}

TEST_CASE("more temporaries than the registry holds still work, and the slots come back", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file_many");
  std::vector<std::unique_ptr<AtomicFile>> files;
  for (std::size_t k = 0; k < kLiveTemporarySlots + 3; ++k) {
    std::string name = "f";
    name += std::to_string(k);
    files.push_back(std::make_unique<AtomicFile>((tmp.path() / name).string()));
  }
  CHECK(liveTemporaryCount() == kLiveTemporarySlots);  // the 3 beyond it are not listed
  for (auto& f : files) f->commit();
  CHECK(liveTemporaryCount() == 0);
  CHECK(temporariesIn(tmp.path()) == 0);
  CHECK(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()) ==
        static_cast<std::ptrdiff_t>(kLiveTemporarySlots + 3));
}

TEST_CASE("commitTogether puts all files in place, or none when a rename fails", "[core][atomic_file]") {
  const test::TempDir tmp("atomic_file_together");
  const fs::path& dir = tmp.path();
  {
    AtomicFile a((dir / "map.png").string()), b((dir / "map.csv").string()), c((dir / "map.json").string());
    a.write("png");
    b.write("csv");
    c.write("json");
    const std::array<AtomicFile*, 3> all = {&a, &b, &c};
    commitTogether(all);
  }
  CHECK(test::readFile(dir / "map.png") == "png");
  CHECK(test::readFile(dir / "map.csv") == "csv");
  CHECK(test::readFile(dir / "map.json") == "json");
  CHECK(temporariesIn(dir) == 0);
  CHECK(liveTemporaryCount() == 0);

  // The second rename fails (a directory appeared at its destination after the temporaries were
  // opened): the first file, already renamed, is taken back, the third never appears.
  const fs::path fresh = dir / "fresh";
  fs::create_directory(fresh);
  {
    AtomicFile a((fresh / "map.png").string()), b((fresh / "map.csv").string()), c((fresh / "map.json").string());
    a.write("png");
    b.write("csv");
    c.write("json");
    fs::create_directory(fresh / "map.csv");
    const std::array<AtomicFile*, 3> all = {&a, &b, &c};
    CHECK_THROWS_WITH(commitTogether(all), Catch::Contains("map.csv: cannot rename into place"));
  }
  CHECK_FALSE(fs::exists(fresh / "map.png"));
  CHECK_FALSE(fs::exists(fresh / "map.json"));
  CHECK(fs::is_directory(fresh / "map.csv"));  // left as it was
  CHECK(temporariesIn(fresh) == 0);
  CHECK(liveTemporaryCount() == 0);
}

}  // namespace ssl
