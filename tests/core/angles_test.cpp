#include "ssltool/core/angles.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

namespace ssl {
namespace {
constexpr double kTol_rad = 1e-12;
}

TEST_CASE("wrapAngle maps into the half-open range from -pi to pi", "[core][angles]") {
  // Hand values: multiples of 2π are removed; −π is the excluded end and maps to +π.
  CHECK(wrapAngle(0.0) == Approx(0.0).margin(kTol_rad));
  CHECK(wrapAngle(kPi) == Approx(kPi).margin(kTol_rad));
  CHECK(wrapAngle(-kPi) == Approx(kPi).margin(kTol_rad));
  CHECK(wrapAngle(3.0 * kPi) == Approx(kPi).margin(1e-9));
  CHECK(wrapAngle(-3.0 * kPi) == Approx(kPi).margin(1e-9));
  CHECK(wrapAngle(2.0 * kPi + 0.25) == Approx(0.25).margin(1e-12));
  CHECK(wrapAngle(-2.0 * kPi - 0.25) == Approx(-0.25).margin(1e-12));
  CHECK(wrapAngle(1.5 * kPi) == Approx(-0.5 * kPi).margin(1e-12));
  CHECK(wrapAngle(1000.0) == Approx(1000.0 - 159.0 * 2.0 * kPi).margin(1e-9));
}

TEST_CASE("wrapAngle property: range and same direction", "[core][angles][property]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> any(-1e4, 1e4);
  for (int i = 0; i < 10000; ++i) {
    const double a = any(rng);
    const double w = wrapAngle(a);
    CAPTURE(a, w);
    REQUIRE(w > -kPi);
    REQUIRE(w <= kPi);
    CHECK(std::cos(w) == Approx(std::cos(a)).margin(1e-9));
    CHECK(std::sin(w) == Approx(std::sin(a)).margin(1e-9));
  }
}

TEST_CASE("angleDifference takes the short way round", "[core][angles]") {
  // From 170° to −170° is +20°, not −340°.
  const double deg = kPi / 180.0;
  CHECK(angleDifference(-170 * deg, 170 * deg) == Approx(20 * deg).margin(1e-12));
  CHECK(angleDifference(170 * deg, -170 * deg) == Approx(-20 * deg).margin(1e-12));
  CHECK(angleDifference(0.3, 0.1) == Approx(0.2).margin(1e-12));
}

TEST_CASE("circularMean averages across the +-pi seam", "[core][angles]") {
  const double deg = kPi / 180.0;
  // 179° and −179° average to 180° (= π), where an arithmetic mean would give 0.
  const std::vector<double> seam = {179 * deg, -179 * deg};
  CHECK(std::abs(wrapAngle(circularMean(seam) - kPi)) < 1e-12);
  // Symmetric spread around 30°: mean exactly 30°.
  const std::vector<double> around30 = {20 * deg, 30 * deg, 40 * deg};
  CHECK(circularMean(around30) == Approx(30 * deg).margin(1e-12));
  // R of identical angles is 1; of two opposite angles 0.
  const std::vector<double> same = {0.7, 0.7, 0.7};
  CHECK(meanResultantLength(same) == Approx(1.0).margin(1e-12));
  const std::vector<double> opposite = {0.0, kPi};
  CHECK(meanResultantLength(opposite) == Approx(0.0).margin(1e-12));
}

TEST_CASE("circularMean refuses empty and cancelling sets", "[core][angles]") {
  const std::vector<double> empty;
  CHECK_THROWS_AS(circularMean(empty), std::invalid_argument);
  CHECK_THROWS_AS(meanResultantLength(empty), std::invalid_argument);
  const std::vector<double> opposite = {0.5, 0.5 + kPi};
  CHECK_THROWS_AS(circularMean(opposite), std::invalid_argument);
}

}  // namespace ssl
