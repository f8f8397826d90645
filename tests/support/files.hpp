// Files for tests: a file's whole contents (support/temp_dir.hpp makes a test's own folder).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace ssl::test {

/// The whole of a file, bytes as they are ("" when it cannot be read).
inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ssl::test
