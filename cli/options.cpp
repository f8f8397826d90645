#include "cli/options.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace ssl::cli {
namespace {
bool parseFinite(std::string_view text, double& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}
}  // namespace

Vec2 parseVec2(std::string_view option, const std::string& text) {
  const std::size_t comma = text.find(',');
  double x = 0, y = 0;
  if (comma == std::string::npos || !parseFinite(std::string_view(text).substr(0, comma), x) ||
      !parseFinite(std::string_view(text).substr(comma + 1), y)) {
    throw InputError(fmt::format("{}: expected two numbers, got '{}'", option, text));
  }
  return {x, y};
}

std::string readInput(std::string_view option, const std::string& path) {
  std::ostringstream text;
  if (path == "-") {
    text << std::cin.rdbuf();
    return text.str();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("{} {}: cannot read the file: {}", option, path, std::strerror(errno)));
  }
  text << in.rdbuf();
  return text.str();
}

void writeOutput(const std::string& path, std::string_view data) {
  if (path == "-") {
    std::fwrite(data.data(), 1, data.size(), stdout);
    std::fflush(stdout);
    return;
  }
  writeFileAtomic(path, data);
}

}  // namespace ssl::cli
