// Parsing helpers shared by the subcommands: option values that CLI11 leaves as text.
#pragma once

#include <string>
#include <string_view>

#include "core/vec2.hpp"

namespace ssl::cli {

/// "X,Y" → Vec2. @throws InputError "--ball-vel: expected two numbers, got 'nan,0'" on anything but
/// two finite numbers separated by a comma.
Vec2 parseVec2(std::string_view option, const std::string& text);

/// The whole of a file, or of standard input for "-". @throws InputError naming `option`.
std::string readInput(std::string_view option, const std::string& path);

/// Writes `data` to `path` atomically, or to standard output for "-".
void writeOutput(const std::string& path, std::string_view data);

}  // namespace ssl::cli
