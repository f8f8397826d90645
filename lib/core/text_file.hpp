// Reading a whole text, bounded: the one read of every whole-text input of the library (a file or
// standard input, under formats/text_input.hpp, and the parameter, field and opponent files), so
// that none reads without limit. Bytes as they are: no newline translation, no encoding check.
// A directory is refused; a device or a FIFO is read like a file, up to the cap
// (kMaxTextInputBytes, core/bounds.hpp), past which the read stops and is refused: /dev/zero ends
// at the cap, not with the memory.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

#include "ssltool/core/bounds.hpp"

namespace ssl {

/// The rest of `in`, at most `cap` bytes.
/// @throws InputError "{prefix}cannot read the file: <reason>" when the stream fails, and
///         "{prefix}larger than the cap of 256 MiB on a whole-text input (docs/bounds.md)" past `cap`.
std::string readStreamText(std::istream& in, std::string_view prefix, std::size_t cap = kMaxTextInputBytes);

/// The whole of the file `path`, at most `cap` bytes.
/// @throws InputError "{prefix}cannot read the file: <reason>" when it cannot be opened or read
///         (reason "it is a directory" for one), or as readStreamText past `cap`.
std::string readTextFile(const std::string& path, std::string_view prefix, std::size_t cap = kMaxTextInputBytes);

}  // namespace ssl
