// Whole-text input of a subcommand: a file, or standard input for "-" (every --input, --state,
// --calib, --imu and --vision). Bytes as they are: no newline translation, no encoding check. A
// directory is refused, and a read stops past kMaxTextInputBytes (256 MiB, core/bounds.hpp) with
// an error: `--input /dev/zero` ends at the cap (core/text_file.hpp does the reading).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "ssltool/core/bounds.hpp"

namespace ssl {

/// The whole of the file `path`, or of standard input when `path` is "-", at most `cap` bytes.
/// @throws InputError "<option> <path>: cannot read the file: <reason>" when the file cannot be
///         opened or is a directory (`option` names the command-line option that gave the path,
///         e.g. "--input"), and "<option> <path>: larger than the cap of 256 MiB on a whole-text
///         input (docs/bounds.md)" past `cap`.
std::string readTextInput(std::string_view option, const std::string& path, std::size_t cap = kMaxTextInputBytes);

}  // namespace ssl
