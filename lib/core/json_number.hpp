// Numbers in text outputs (JSON Lines, CSV): rounded to what a measurement of the league can tell
// apart, unless the user asks for every digit (`--precision full`). One home for the quanta:
//
//   quantity                      quantum        decimals (SI unit)
//   position, length              0.1 mm         4 (m)
//   angle                         1 mrad         3 (rad)
//   speed, angular speed          1 mm/s, 1 mrad/s  3 (m/s, rad/s)
//   time                          1 µs           6 (s)
//
// Rounded output is the shortest text of the value rounded to those decimals ("1.5", not "1.5000";
// "0", never "-0"), so a denormal or a -0.0 leaves as 0. Full output is the shortest text that reads
// back to the same double (fmt's "{}"). Both are valid JSON for a finite value; a value that is not
// finite is written as null (JSON has no NaN or infinity).
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

namespace ssl {

/// How outputs write numbers: rounded to the quanta above (the default) or every digit.
enum class NumberPrecision { kRounded, kFull };

/// Decimal places of a rounded quantity, by kind (the table above).
inline constexpr int kPositionDecimals = 4;  ///< 0.1 mm in m
inline constexpr int kAngleDecimals = 3;     ///< 1 mrad in rad
inline constexpr int kSpeedDecimals = 3;     ///< 1 mm/s in m/s, 1 mrad/s in rad/s
inline constexpr int kTimeDecimals = 6;      ///< 1 µs in s

/// Appends `value` to `out` as JSON: rounded to `decimals` places (0..9) or in full.
inline void appendJsonNumber(std::string& out, double value, int decimals, NumberPrecision precision) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  if (precision == NumberPrecision::kFull) {
    fmt::format_to(std::back_inserter(out), "{}", value);
    return;
  }
  const std::size_t start = out.size();
  fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
  if (decimals > 0) {  // trim trailing zeros, then a bare point
    std::size_t end = out.size();
    while (out[end - 1] == '0') --end;
    if (out[end - 1] == '.') --end;
    out.resize(end);
  }
  if (out.compare(start, std::string::npos, "-0") == 0) out.replace(start, 2, "0");
}

}  // namespace ssl
