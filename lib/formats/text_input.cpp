#include "ssltool/formats/text_input.hpp"

#include <iostream>

#include <fmt/format.h>

#include "ssltool/core/text_file.hpp"

namespace ssl {

std::string readTextInput(std::string_view option, const std::string& path, std::size_t cap) {
  const std::string prefix = fmt::format("{} {}: ", option, path);
  if (path == "-") return readStreamText(std::cin, prefix, cap);
  return readTextFile(path, prefix, cap);
}

}  // namespace ssl
