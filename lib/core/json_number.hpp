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

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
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

namespace detail {

inline constexpr double kPowersOf10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};

/// `value` rounded to `decimals` places as fmt's "{:.{decimals}f}" writes it, trailing zeros and a
/// bare point dropped, "-0" written as "0".
inline void appendRounded(std::string& out, double value, int decimals) {
  // The fast way: value·10^decimals to the nearest integer, printed with a point put in. It rounds as
  // fmt does (the exact binary value, correctly) unless the product lies so close to half-way
  // between two integers that its own rounding error (at most |scaled|·2^-53) could have moved it
  // across; those, exact ties among them, and values too large for it go to fmt.
  const double scaled = value * kPowersOf10[decimals];
  const double nearest = std::nearbyint(scaled);
  const double from_half = 0.5 - std::abs(scaled - nearest);
  if (std::abs(scaled) < 0x1p52 && from_half > std::abs(scaled) * 0x1p-52) {
    const auto n = static_cast<long long>(nearest);
    char digits[24];
    const std::size_t count =
        static_cast<std::size_t>(std::to_chars(digits, digits + sizeof digits, n < 0 ? -n : n).ptr - digits);
    const auto d = static_cast<std::size_t>(decimals);
    const std::size_t whole = count > d ? count - d : 0;  // digits before the point
    std::size_t last = count;                               // the fraction ends before trailing zeros
    while (last > whole && digits[last - 1] == '0') --last;
    char text[48];  // "-", the whole part ("0" below 1), ".", zeros after the point, the fraction
    char* p = text;
    if (n < 0) *p++ = '-';
    if (whole == 0) {
      *p++ = '0';
    } else {
      std::memcpy(p, digits, whole);
      p += whole;
    }
    if (last > whole) {
      *p++ = '.';
      if (count < d) {
        std::memset(p, '0', d - count);
        p += d - count;
      }
      std::memcpy(p, digits + whole, last - whole);
      p += last - whole;
    }
    out.append(text, static_cast<std::size_t>(p - text));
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
  if (out.compare(start, std::string::npos, "-0") == 0) {  // a negative value rounded to zero
    out.resize(start);
    out += '0';
  }
}

}  // namespace detail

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
  detail::appendRounded(out, value, decimals);
}

/// Appends the integer `value` to `out` as JSON (counts, ids: no quantum).
inline void appendJsonInteger(std::string& out, long long value) {
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
  out.append(digits, static_cast<std::size_t>(end - digits));
}

}  // namespace ssl
