#include "ssltool/formats/text_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/text_file.hpp"

namespace ssl {

InputStream::InputStream(std::string_view option, const std::string& path)
    : source_(fmt::format("{} {}", option, path)) {
  // The words core/text_file.hpp uses for a whole-text read.
  const auto refuse = [&](std::string_view reason) {
    if (owned_) ::close(fd_);
    throw InputError(fmt::format("{}: cannot read the file: {}", source_, reason));
  };
  if (path == "-") {
    fd_ = STDIN_FILENO;
  } else {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) refuse(std::strerror(errno));
    owned_ = true;
  }
  struct stat info {};
  if (::fstat(fd_, &info) != 0) refuse(std::strerror(errno));
  if (S_ISDIR(info.st_mode)) refuse("it is a directory");
}

InputStream::~InputStream() {
  if (owned_) ::close(fd_);
}

std::size_t InputStream::read(char* data, std::size_t size) {
  for (;;) {
    const ssize_t n = ::read(fd_, data, size);
    if (n >= 0) return static_cast<std::size_t>(n);
    if (errno != EINTR) throw std::runtime_error(fmt::format("{}: read failed: {}", source_, std::strerror(errno)));
  }
}

std::string readTextInput(std::string_view option, const std::string& path, std::size_t cap) {
  const std::string prefix = fmt::format("{} {}: ", option, path);
  if (path == "-") return readStreamText(std::cin, prefix, cap);
  return readTextFile(path, prefix, cap);
}

}  // namespace ssl
