#include "ssltool/core/text_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

[[noreturn]] void failTooLarge(std::string_view prefix, std::size_t cap) {
  const std::string size = cap >= (std::size_t{1} << 20) && cap % (std::size_t{1} << 20) == 0
                               ? fmt::format("{} MiB", cap >> 20)
                               : fmt::format("{} bytes", cap);
  throw InputError(fmt::format("{}larger than the cap of {} on a whole-text input (docs/bounds.md)", prefix, size));
}

}  // namespace

std::string readStreamText(std::istream& in, std::string_view prefix, std::size_t cap) {
  std::string text;
  std::vector<char> chunk(std::size_t{1} << 20);
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got > cap - text.size()) failTooLarge(prefix, cap);
    text.append(chunk.data(), got);
  }
  if (in.bad()) throw InputError(fmt::format("{}cannot read the file: {}", prefix, std::strerror(errno)));
  return text;
}

std::string readTextFile(const std::string& path, std::string_view prefix, std::size_t cap) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(fmt::format("{}cannot read the file: it is a directory", prefix));
  }
  // A regular file's size is known: past the cap it is refused unread.
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > cap) failTooLarge(prefix, cap);
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(fmt::format("{}cannot read the file: {}", prefix, std::strerror(errno != 0 ? errno : ENOENT)));
  }
  return readStreamText(in, prefix, cap);
}

}  // namespace ssl
