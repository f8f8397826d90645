// Whole-text input of a subcommand: a file, or standard input for "-" (every --input, --state,
// --calib, --imu and --vision). Bytes as they are: no newline translation, no encoding check.
#pragma once

#include <string>
#include <string_view>

namespace ssl {

/// The whole of the file `path`, or of standard input when `path` is "-".
/// @throws InputError "<option> <path>: cannot read the file: <reason>" when the file cannot be
///         opened (`option` names the command-line option that gave the path, e.g. "--input").
std::string readTextInput(std::string_view option, const std::string& path);

}  // namespace ssl
