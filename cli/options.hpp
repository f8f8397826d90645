// Parsing helpers shared by the subcommands: option values that CLI11 leaves as text.
#pragma once

#include <optional>
#include <string>
#include <vector>
#include <string_view>

#include <CLI/CLI.hpp>

#include "ssltool/core/json_number.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl::cli {

/// The numbers of `text` split at `separator` (spaces around each allowed), or nothing when a part
/// is not a finite number or, with `count` > 0, when there are not exactly `count` parts.
std::optional<std::vector<double>> parseNumbers(std::string_view text, char separator, std::size_t count = 0);

/// "X,Y" → Vec2. @throws InputError "--ball-vel: expected two numbers, got 'nan,0'" on anything but
/// two finite numbers separated by a comma.
Vec2 parseVec2(std::string_view option, const std::string& text);

/// Registers `--precision rounded|full` (default rounded: core/json_number.hpp's quanta) on `app`.
void addPrecisionOption(CLI::App& app, NumberPrecision& precision);

}  // namespace ssl::cli
