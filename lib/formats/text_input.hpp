// Text input of a subcommand: a file, or standard input for "-" (every --input, --state, --calib,
// --imu and --vision), read whole (readTextInput) or in chunks (InputStream, what the JSON Lines
// reader streams from). Bytes as they are: no newline translation, no encoding check. A directory
// is refused. A whole-text read stops past kMaxTextInputBytes (256 MiB, core/bounds.hpp) with an
// error (core/text_file.hpp does the reading); a stream has no cap: its reader bounds what it
// holds (the JSON Lines reader: a batch and a line).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ssltool/core/bounds.hpp"

namespace ssl {

/// A file or standard input, read a chunk at a time.
class InputStream {
 public:
  /// Opens `path` ("-": standard input); `option` names the command-line option that gave it.
  /// @throws InputError "<option> <path>: cannot read the file: <reason>" when it cannot be opened
  ///         or is a directory ("it is a directory").
  InputStream(std::string_view option, const std::string& path);
  ~InputStream();
  InputStream(const InputStream&) = delete;
  InputStream& operator=(const InputStream&) = delete;

  /// Reads up to `size` bytes into `data`; 0 at the end of the input.
  /// @throws std::runtime_error "<option> <path>: read failed: <reason>" on a read error.
  std::size_t read(char* data, std::size_t size);
  /// "<option> <path>", how messages name this input.
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  int fd_ = -1;
  bool owned_ = false;  // a file we opened (standard input is not closed)
};

/// The whole of the file `path`, or of standard input when `path` is "-", at most `cap` bytes.
/// @throws InputError "<option> <path>: cannot read the file: <reason>" when the file cannot be
///         opened or is a directory (`option` names the command-line option that gave the path,
///         e.g. "--input"), and "<option> <path>: larger than the cap of 256 MiB on a whole-text
///         input (docs/bounds.md)" past `cap`.
std::string readTextInput(std::string_view option, const std::string& path, std::size_t cap = kMaxTextInputBytes);

}  // namespace ssl
