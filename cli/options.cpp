#include "cli/options.hpp"

#include <cerrno>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/error.hpp"

namespace ssl::cli {
namespace {
bool parseFinite(std::string_view text, double& value) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}
}  // namespace

std::optional<std::vector<double>> parseNumbers(std::string_view text, char separator, std::size_t count) {
  std::vector<double> out;
  for (std::size_t start = 0;;) {
    const std::size_t end = std::min(text.find(separator, start), text.size());
    std::string_view part = text.substr(start, end - start);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    double value = 0;
    if (!parseFinite(part, value)) return std::nullopt;
    out.push_back(value);
    if (end == text.size()) break;
    start = end + 1;
  }
  if (count > 0 && out.size() != count) return std::nullopt;
  return out;
}

Vec2 parseVec2(std::string_view option, const std::string& text) {
  const auto xy = parseNumbers(text, ',', 2);
  if (!xy) throw InputError(fmt::format("{}: expected two numbers, got '{}'", option, text));
  return {(*xy)[0], (*xy)[1]};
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

void forEachInputLine(std::string_view text, const std::function<void(std::size_t, std::string_view)>& on_line) {
  std::size_t line_no = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank lines carry nothing
    on_line(line_no, line);
  }
}

}  // namespace ssl::cli
