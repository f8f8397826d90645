#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>

#include "ssltool/core/json_number.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

std::string rounded(double v, int decimals) {
  std::string s;
  appendJsonNumber(s, v, decimals, NumberPrecision::kRounded);
  return s;
}
std::string full(double v) {
  std::string s;
  appendJsonNumber(s, v, 0, NumberPrecision::kFull);
  return s;
}

TEST_CASE("rounded numbers keep the quantum and drop what is below it", "[json_number]") {
  CHECK(rounded(1.23456789, kPositionDecimals) == "1.2346");
  CHECK(rounded(1.5, kPositionDecimals) == "1.5");
  CHECK(rounded(-2.0, kPositionDecimals) == "-2");
  CHECK(rounded(3.14159265, kAngleDecimals) == "3.142");
  CHECK(rounded(12.0000004, kTimeDecimals) == "12");
  CHECK(rounded(0.0000126, kPositionDecimals) == "0");
}

TEST_CASE("rounded output never writes a denormal or a negative zero", "[json_number]") {
  CHECK(rounded(8.75e-283, kPositionDecimals) == "0");
  CHECK(rounded(-0.0, kPositionDecimals) == "0");
  CHECK(rounded(-0.00001, kPositionDecimals) == "0");
  CHECK(rounded(-0.00006, kPositionDecimals) == "-0.0001");
}

// fmt's fixed notation of `v` to `decimals` places, trailing zeros and a bare point dropped, "-0" as
// "0": what appendJsonNumber's rounded output is defined to be (it takes a faster way where that
// gives the same text).
std::string fmtRounded(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (decimals > 0) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

TEST_CASE("rounded numbers are fmt's fixed notation, ties and near-ties included", "[json_number]") {
  // Exact ties go to fmt (round half to even on the binary value): 0.25 to 1 place is 0.2, 0.75 0.8.
  CHECK(rounded(0.25, 1) == "0.2");
  CHECK(rounded(0.75, 1) == "0.8");
  CHECK(rounded(2.5, 0) == "2");
  CHECK(rounded(-0.125, 2) == "-0.12");
  // Below one with leading zeros in the fraction, and large values past the integer path.
  CHECK(rounded(0.000123, kTimeDecimals) == "0.000123");
  CHECK(rounded(-0.0500, kPositionDecimals) == "-0.05");
  CHECK(rounded(1.7e9 + 0.1234567, kTimeDecimals) == fmtRounded(1.7e9 + 0.1234567, kTimeDecimals));
  CHECK(rounded(1e300, kPositionDecimals) == fmtRounded(1e300, kPositionDecimals));
  // A seeded sweep: random magnitudes, and values one ulp either side of a half-way point.
  std::mt19937_64 rng(test::propertySeed());
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-10, 10), places(0, 9);
  const std::uint64_t count = test::propertyCount(200000);
  for (std::uint64_t i = 0; i < count; ++i) {
    const int decimals = places(rng);
    double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    if (i % 2 == 1) {
      const double half = (std::floor(mantissa(rng) * 1e4) + 0.5) / std::pow(10.0, decimals);
      v = i % 4 == 1 ? std::nextafter(half, 1e300) : i % 8 == 3 ? std::nextafter(half, -1e300) : half;
    }
    const std::string got = rounded(v, decimals);
    const std::string want = fmtRounded(v, decimals);
    if (got != want) {
      CAPTURE(v, decimals);
      CHECK(got == want);
    }
  }
}

TEST_CASE("appendJsonInt writes integers as they are", "[json_number]") {
  const auto text = [](long long value) {
    std::string s = "[";
    appendJsonInt(s, value);
    return s;
  };
  CHECK(text(0) == "[0");
  CHECK(text(-15) == "[-15");
  CHECK(text(std::numeric_limits<long long>::min()) == "[-9223372036854775808");
}

TEST_CASE("full precision reads back to the same double", "[json_number]") {
  for (double v : {0.1, 1.0 / 3.0, -123.456789012345, 8.75e-283, 6.02e23}) {
    CHECK(std::stod(full(v)) == v);
  }
  CHECK(full(2.0) == "2");
}

TEST_CASE("a value that is not finite is written as null", "[json_number]") {
  CHECK(rounded(std::numeric_limits<double>::quiet_NaN(), 3) == "null");
  CHECK(full(std::numeric_limits<double>::infinity()) == "null");
}

std::string fixed(double v, int decimals) {
  std::string s;
  appendFixed(s, v, decimals);
  return s;
}

TEST_CASE("appendFixed writes what fmt's {:.Nf} writes", "[json_number]") {
  // Ties, values a hair either side of them, negative values that round to zero, -0, denormals,
  // the end of the integer path (2^53 after scaling) and beyond it.
  const double cases[] = {0.0,      -0.0,       0.5,         1.5,          2.5,     0.00005,  0.00015, 1.00005,
                          -0.00005, -0.00001,   0.125,       0.375,        1e-320,  -1e-320,  2.675,   1.0005,
                          0.0001,   0.99999995, 9.99999995,  123456.78905, 1e15,    9.007e15, 1e16,    -1e22,
                          1e300,    5e-7,       0.000000499, 0.3 - 0.1,    1.0 / 3, 2.0 / 3,  1e-5,    4503599627370497.5};
  for (const double v : cases) {
    for (int d = 0; d <= 9; ++d) {
      CAPTURE(v, d);
      CHECK(fixed(v, d) == fmt::format("{:.{}f}", v, d));
    }
  }
  CHECK(fixed(1.5, 4) == "1.5000");
  CHECK(fixed(-0.00001, 4) == "-0.0000");
  CHECK(fixed(std::numeric_limits<double>::quiet_NaN(), 3) == "nan");
}

TEST_CASE("appendFixed agrees with fmt on random values (property)", "[json_number][property]") {
  const std::uint64_t seed = test::propertySeed();
  const std::uint64_t count = test::propertyCount(200000);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 17), decimals(0, 9), digits(1, 12);
  std::uint64_t mismatches = 0;
  for (std::uint64_t n = 0; n < count; ++n) {
    double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    const int d = decimals(rng);
    if (n % 2 == 1) {  // a decimal with few digits, the values that sit on or near a tie
      const double scale = std::pow(10.0, digits(rng));
      v = std::round(v * scale) / scale;
      if (n % 4 == 3) {  // one ulp off it
        v = std::nextafter(v, n % 8 == 7 ? 1e300 : -1e300);
      }
    }
    const std::string expected = fmt::format("{:.{}f}", v, d);
    if (fixed(v, d) != expected) {
      ++mismatches;
      CAPTURE(seed, n, v, d, expected);
      CHECK(fixed(v, d) == expected);
    }
  }
  CHECK(mismatches == 0);
}

}  // namespace
}  // namespace ssl
