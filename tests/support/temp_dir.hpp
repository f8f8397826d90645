// A temporary folder of one test's own, removed with all it holds when the test ends, passed or
// failed: a REQUIRE that throws unwinds through the destructor. It lies in the temporary directory
// (std::filesystem::temp_directory_path(): $TMPDIR, else /tmp). Under ctest every test gets a
// private TMPDIR, and a last check fails when anything is left in it (tests/CMakeLists.txt), so a
// folder this class could not remove is reported there, not here.
#pragma once

#include <stdlib.h>  // mkdtemp

#include <cerrno>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace ssl::test {

class TempDir {
 public:
  /// Creates the new, empty folder <temporary directory>/ssltool_test_<name>_XXXXXX (mkdtemp: a
  /// name no other test or process holds).
  /// @throws std::system_error when it cannot be created.
  explicit TempDir(std::string_view name)
      : string_((std::filesystem::temp_directory_path() / ("ssltool_test_" + std::string(name) + "_XXXXXX")).string()) {
    if (::mkdtemp(string_.data()) == nullptr) {
      throw std::system_error(errno, std::generic_category(), "cannot create the test folder " + string_);
    }
    path_ = string_;
  }

  /// Removes the folder and everything in it; errors are ignored (a destructor must not throw).
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }

  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The path as text, for the shell commands of the end-to-end tests.
  const std::string& string() const { return string_; }

 private:
  std::string string_;
  std::filesystem::path path_;
};

}  // namespace ssl::test
