#include "ssltool/formats/text_input.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"

namespace ssl {

std::string readTextInput(std::string_view option, const std::string& path) {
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

}  // namespace ssl
