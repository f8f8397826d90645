// Numbers in text outputs (JSON Lines, CSV): rounded to what a measurement of the league can tell
// apart, unless the user asks for every digit (`--precision full`). One home for the quanta:
//
//   quantity                      quantum        decimals (SI unit)
//   position, length              0.1 mm         4 (m)
//   angle                         1 mrad         3 (rad)
//   speed, angular speed          1 mm/s, 1 mrad/s  3 (m/s, rad/s)
//   time                          1 µs           6 (s)
//   confidence (0..1)             0.001          3
//
// Rounded output is the shortest text of the value rounded to those decimals ("1.5", not "1.5000";
// "0", never "-0"), so a denormal or a -0.0 leaves as 0. Full output is the shortest text that reads
// back to the same double (fmt's "{}"). Both are valid JSON for a finite value; a value that is not
// finite is written as null (JSON has no NaN or infinity).
//
// Speed (issue #15, point 6): `log export` writes some 15 million numbers for a 5-minute log, so the
// rounding is done in integers where that is exact: appendFixed writes what fmt's "{:.Nf}" writes
// (the decimal value of the double, correctly rounded), taking fmt's own path only for a value that
// is too large for the integers or too close to a tie between two outputs to tell on doubles.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include <fmt/format.h>

namespace ssl {

/// How outputs write numbers: rounded to the quanta above (the default) or every digit.
enum class NumberPrecision { kRounded, kFull };

/// Decimal places of a rounded quantity, by kind (the table above).
inline constexpr int kPositionDecimals = 4;  ///< 0.1 mm in m
inline constexpr int kAngleDecimals = 3;     ///< 1 mrad in rad
inline constexpr int kSpeedDecimals = 3;     ///< 1 mm/s in m/s, 1 mrad/s in rad/s
inline constexpr int kTimeDecimals = 6;      ///< 1 µs in s
inline constexpr int kConfidenceDecimals = 3;  ///< a camera's detection confidence, in [0, 1]

/// Appends `value` with `decimals` (0..9) places, as fmt's "{:.Nf}" writes it: "1.5000", "-0.0000"
/// for -0.00001, "nan" and "inf" for what is not finite.
inline void appendFixed(std::string& out, double value, int decimals) {
  static constexpr std::array<std::uint64_t, 10> kPow10 = {1,      10,      100,      1000,      10000,
                                                           100000, 1000000, 10000000, 100000000, 1000000000};
  if (decimals >= 0 && decimals <= 9 && std::isfinite(value)) {
    const double a = std::fabs(value) * static_cast<double>(kPow10[static_cast<std::size_t>(decimals)]);
    // a is |value|·10^d within half an ulp (10^d is exact): below 2^53 its fraction is exact, and
    // where it is further than that from one half, it rounds as the exact product does.
    if (a < 0x1p53) {
      const double whole = std::floor(a);
      const double fraction = a - whole;
      if (std::fabs(fraction - 0.5) > a * 0x1p-52) {
        const std::uint64_t n = static_cast<std::uint64_t>(whole) + (fraction > 0.5 ? 1 : 0);
        const std::uint64_t scale = kPow10[static_cast<std::size_t>(decimals)];
        char digits[24];
        char* p = digits + sizeof digits;
        std::uint64_t part = n % scale;
        for (int k = 0; k < decimals; ++k, part /= 10) *--p = static_cast<char>('0' + part % 10);
        if (decimals > 0) *--p = '.';
        part = n / scale;
        do {
          *--p = static_cast<char>('0' + part % 10);
          part /= 10;
        } while (part > 0);
        if (std::signbit(value)) *--p = '-';
        out.append(p, digits + sizeof digits);
        return;
      }
    }
  }
  fmt::format_to(std::back_inserter(out), "{:.{}f}", value, decimals);
}

/// Appends `value` to `out` as JSON: rounded to `decimals` places (0..9) or in full.
inline void appendJsonNumber(std::string& out, double value, int decimals, NumberPrecision precision) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  if (precision == NumberPrecision::kFull) {
    char text[32];
    out.append(text, fmt::format_to(text, "{}", value));
    return;
  }
  const std::size_t start = out.size();
  appendFixed(out, value, decimals);
  if (decimals > 0) {  // trim trailing zeros, then a bare point
    std::size_t end = out.size();
    while (out[end - 1] == '0') --end;
    if (out[end - 1] == '.') --end;
    out.resize(end);
  }
  if (out.size() - start == 2 && out[start] == '-' && out[start + 1] == '0') {  // "-0": a negative value rounded to 0
    out.resize(start);
    out += '0';
  }
}

/// Appends an integer (an id, a count) as JSON: its decimal digits.
template <typename Int>
inline void appendJsonInt(std::string& out, Int value) {
  static_assert(std::is_integral_v<Int>, "integers only: appendJsonNumber writes the others");
  char text[24];
  const char* end = std::to_chars(text, text + sizeof text, value).ptr;
  out.append(text, static_cast<std::size_t>(end - text));
}

}  // namespace ssl
