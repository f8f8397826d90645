#include "ssltool/core/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ssl {
namespace {
std::runtime_error ioError(std::string_view what, const std::string& path) {
  return std::runtime_error(fmt::format("{}: {}: {}", path, what, std::strerror(errno)));
}
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), final_path_(path_) {
  struct stat st {};
  if (::lstat(path_.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    // Replace the file the link names, never the link.
    char* resolved = ::realpath(path_.c_str(), nullptr);
    if (resolved == nullptr) {
      throw ioError("is a symbolic link that resolves to no file", path_);
    }
    final_path_ = resolved;
    std::free(resolved);
  }
  if (::stat(final_path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISFIFO(st.st_mode)) {
      file_ = std::fopen(final_path_.c_str(), "wb");  // in place, as a shell's `>`
      if (file_ == nullptr) {
        throw ioError("cannot open file", path_);
      }
      return;
    }
    errno = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
    throw ioError("cannot write there (not a regular file)", path_);
  }
  std::string pattern = final_path_ + ".tmp.XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    throw ioError("cannot create file", path_);
  }
  tmp_path_ = pattern;
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    ::close(fd);
    ::unlink(tmp_path_.c_str());
    throw ioError("cannot open file", path_);
  }
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
  }
  if (!committed_ && !tmp_path_.empty()) {
    ::unlink(tmp_path_.c_str());
  }
}

void AtomicFile::write(std::string_view data) {
  if (file_ == nullptr || std::fwrite(data.data(), 1, data.size(), file_) != data.size()) {
    throw ioError("write failed", path_);
  }
}

void AtomicFile::commit() {
  if (file_ == nullptr) {
    throw std::runtime_error(fmt::format("{}: commit of a closed file", path_));
  }
  if (!writesThrough()) {
    // mkstemp creates 0600; a result file should be readable like any other the user writes.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(::fileno(file_), 0666 & ~mask);
  }
  const bool flushed = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!flushed || !closed) {
    throw ioError("write failed", path_);
  }
  if (!writesThrough() && std::rename(tmp_path_.c_str(), final_path_.c_str()) != 0) {
    throw ioError("cannot rename into place", path_);
  }
  committed_ = true;
}

void writeFileAtomic(const std::string& path, std::string_view data) {
  AtomicFile file(path);
  file.write(data);
  file.commit();
}

}  // namespace ssl
