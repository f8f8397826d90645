#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "ssltool/core/json_number.hpp"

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

}  // namespace
}  // namespace ssl
