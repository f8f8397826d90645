// Option helpers shared by the subcommands: the checks every option value goes through before a
// subcommand sees it (a number's range, a choice, no empty value) and values CLI11 leaves as text.
//
// Every message these produce is one short line: a value is shown through ssl::quotedValue (cut to
// 80 characters, its control and non-UTF-8 bytes escaped) and a range is written as an interval,
// e.g. `--res: 0 is out of range: must be in (0, 1] m`.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include <CLI/CLI.hpp>

#include "ssltool/core/json_number.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl::cli {

/// The values a number option accepts: from lo to hi, each end included unless open; an infinite
/// end is no bound (the option's type still bounds an integer). `unit` follows the range in
/// messages and help ("m", "s"; empty for a count).
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  std::string_view unit = {};

  /// "(0, 1] m", "[0, 1024]", ">= 1", "> 0 s"; empty for any number.
  std::string text() const;
};

/// Any finite number (still no text, no nan, no inf).
inline constexpr NumberRange kAnyNumber{};
/// (0, inf) in `unit`.
constexpr NumberRange positive(std::string_view unit = {}) {
  return {0.0, std::numeric_limits<double>::infinity(), true, false, unit};
}
/// [lo, inf) in `unit`.
constexpr NumberRange atLeast(double lo, std::string_view unit = {}) {
  return {lo, std::numeric_limits<double>::infinity(), false, false, unit};
}

/// The largest --threads (and the range every --threads takes: [0, kMaxThreads], 0 for all cores).
inline constexpr int kMaxThreads = 1024;

namespace detail {
/// What a number option's type holds: whole numbers or not, and its limits.
struct NumberType {
  bool integer = false;
  std::int64_t min = 0;
  std::uint64_t max = 0;
};
/// Checks `text` against `type` and `range`; on success rewrites it in plain decimal (so that CLI11
/// reads exactly the number checked: no octal "010", no hex) and returns "", else the message.
std::string checkNumber(std::string& text, const NumberType& type, const NumberRange& range);
}  // namespace detail

/// The check of an option of type T (an integer or floating type) in `range`:
/// `--every: -1 is out of range: must be >= 1`, `--res: expected a number, got 'abc'`. Attach it
/// with `->transform(numberIn<T>(...))` (it rewrites the value to plain decimal). Its name is
/// "number": cli/main.cpp refuses to start with a number option that has none.
template <class T>
CLI::Validator numberIn(const NumberRange& range) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  detail::NumberType type;
  type.integer = std::is_integral_v<T>;
  if constexpr (std::is_integral_v<T>) {
    type.min = static_cast<std::int64_t>(std::numeric_limits<T>::min());
    type.max = static_cast<std::uint64_t>(std::numeric_limits<T>::max());
  }
  return CLI::Validator([type, range](std::string& text) { return detail::checkNumber(text, type, range); },
                        range.text(), "number");
}

/// Adds `--threads` (OpenMP threads, 0 for all cores, at most kMaxThreads) with `help`.
CLI::Option* addThreadsOption(CLI::App& app, int& threads, const std::string& help);

/// The check of a text option that takes one of `choices`:
/// `--mode: expected pursuit, intercept or best, got 'xyz'`.
CLI::Validator oneOf(std::initializer_list<std::string_view> choices);

/// Makes every option of `app` and of its subcommands, at any depth, that takes a value refuse an
/// empty one (`--input ''`: "--input: empty value"), and checks (SSL_DEMAND: a bug of ours
/// otherwise) that every number option carries a numberIn check. Called by main once all is
/// registered.
void refuseEmptyValues(CLI::App& app);

/// Whether `option` appeared on the command line (options with a default are never empty).
inline bool given(const CLI::Option* option) { return option != nullptr && option->count() > 0; }

/// The numbers of `text` split at `separator` (spaces around each allowed), or nothing when a part
/// is not a finite number or, with `count` > 0, when there are not exactly `count` parts.
std::optional<std::vector<double>> parseNumbers(std::string_view text, char separator, std::size_t count = 0);

/// "X,Y" → Vec2. @throws InputError "--ball-vel: expected two numbers, got 'nan,0'" on anything but
/// two finite numbers separated by a comma.
Vec2 parseVec2(std::string_view option, const std::string& text);

/// Registers `--precision rounded|full` (default rounded: core/json_number.hpp's quanta) on `app`.
void addPrecisionOption(CLI::App& app, NumberPrecision& precision);

}  // namespace ssl::cli
