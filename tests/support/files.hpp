// Files for tests: a fresh temporary folder, and a file's whole contents.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

namespace ssl::test {

/// An empty folder of its own for one test: the temporary directory / "<prefix>_<pid>_<name>".
inline std::filesystem::path freshTestDir(std::string_view prefix, std::string_view name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (std::string(prefix) + "_" + std::to_string(::getpid()) + "_" + std::string(name));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// The whole of a file, bytes as they are ("" when it cannot be read).
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ssl::test
