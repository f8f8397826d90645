#include "ssltool/formats/text_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/error.hpp"

namespace ssl {
namespace {
constexpr std::size_t kBufferBytes = std::size_t{1} << 16;

std::runtime_error stdoutError() {
  return std::runtime_error(fmt::format("stdout: write failed: {}", std::strerror(errno)));
}
}  // namespace

TextOutput::TextOutput(Kind kind) : kind_(kind) {}
TextOutput::TextOutput(TextOutput&&) noexcept = default;
TextOutput& TextOutput::operator=(TextOutput&&) noexcept = default;
TextOutput::~TextOutput() = default;

TextOutput TextOutput::file(const std::string& path) {
  TextOutput out(Kind::kFile);
  out.file_ = std::make_unique<AtomicFile>(path);
  return out;
}

TextOutput TextOutput::fileOrStdout(const std::string& path) {
  return path == "-" ? TextOutput(Kind::kStdout) : file(path);
}

TextOutput TextOutput::memory() { return TextOutput(Kind::kMemory); }

void TextOutput::write(std::string_view data) {
  SSL_DEMAND(!committed_);
  if (kind_ != Kind::kMemory && buffer_.empty() && data.size() >= kBufferBytes) {  // no copy of a large write
    flush(data);
    return;
  }
  buffer_ += data;
  if (kind_ != Kind::kMemory && buffer_.size() >= kBufferBytes) flush();
}

void TextOutput::flush(std::string_view data) {
  if (kind_ == Kind::kFile) {
    file_->write(data);
  } else if (kind_ == Kind::kStdout) {
    if (std::fwrite(data.data(), 1, data.size(), stdout) != data.size()) throw stdoutError();
  }
}

void TextOutput::flush() {
  flush(buffer_);
  buffer_.clear();
}

void TextOutput::commit() {
  SSL_DEMAND(!committed_);
  if (kind_ != Kind::kMemory) flush();
  committed_ = true;
  if (kind_ == Kind::kFile) {
    file_->commit();
  } else if (kind_ == Kind::kStdout && std::fflush(stdout) != 0) {
    throw stdoutError();
  }
}

const std::string& TextOutput::text() const {
  SSL_DEMAND(kind_ == Kind::kMemory);
  return buffer_;
}

}  // namespace ssl
