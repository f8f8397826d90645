// Parsing helpers shared by the subcommands: option values that CLI11 leaves as text.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include "ssltool/core/vec2.hpp"

namespace ssl::cli {

/// The numbers of `text` split at `separator` (spaces around each allowed), or nothing when a part
/// is not a finite number or, with `count` > 0, when there are not exactly `count` parts.
std::optional<std::vector<double>> parseNumbers(std::string_view text, char separator, std::size_t count = 0);

/// "X,Y" → Vec2. @throws InputError "--ball-vel: expected two numbers, got 'nan,0'" on anything but
/// two finite numbers separated by a comma.
Vec2 parseVec2(std::string_view option, const std::string& text);

/// The whole of a file, or of standard input for "-". @throws InputError naming `option`.
std::string readInput(std::string_view option, const std::string& path);

/// Calls `on_line(line_no, line)` for each non-blank line of `text` (numbered from 1, a trailing
/// '\r' removed): the one reader of JSON Lines input (--input) for every subcommand.
void forEachInputLine(std::string_view text, const std::function<void(std::size_t, std::string_view)>& on_line);

/// Writes `data` to `path` atomically, or to standard output for "-".
void writeOutput(const std::string& path, std::string_view data);

}  // namespace ssl::cli
