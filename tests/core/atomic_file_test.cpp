#include "ssltool/core/atomic_file.hpp"

#include <filesystem>
#include <fstream>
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

}  // namespace ssl
