// Tests of the plausibility bounds (core/bounds.hpp): where each bound lies, both ends included,
// and the messages every validator shares.
#include "ssltool/core/bounds.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "support/input_error.hpp"
#include "ssltool/core/field_params.hpp"

namespace ssl {

using test::inputErrorOf;

TEST_CASE("a speed is plausible up to 20 m/s, whatever its direction", "[core][bounds]") {
  CHECK(isPlausibleSpeed({20.0, 0.0}));
  CHECK(isPlausibleSpeed({12.0, -16.0}));  // |(12, -16)| = 20 exactly
  CHECK_FALSE(isPlausibleSpeed({12.0, 16.1}));
  CHECK_FALSE(isPlausibleSpeed({1e200, 0.0}));  // its square would overflow: refused, not infinite
  CHECK_FALSE(isPlausibleSpeed({std::nan(""), 0.0}));
  CHECK(inputErrorOf([] { checkSpeed({1e200, 0}, "", "--ball-vel"); }) ==
        "--ball-vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  CHECK(inputErrorOf([] { checkSpeed({std::numeric_limits<double>::infinity(), 0}, "line 2: ", "ball_vel"); }) ==
        "line 2: ball_vel: expected finite numbers, got inf,0");
  CHECK(inputErrorOf([] { checkSpeed({0, -20}, "", "v"); }) == "(no error)");
}

TEST_CASE("a world state's position lies within 10 x the field and its boundary", "[core][bounds]") {
  // Division A: 12 x 9 m, boundaries 0.6 m behind the goal lines and 0.3 m beside the touch lines,
  // so |x| <= 10 (6 + 0.6) = 66 m and |y| <= 10 (4.5 + 0.3) = 48 m.
  const FieldGeometry field = divisionField("A");
  CHECK(isPlausiblePosition(field, {66.0, 48.0}));
  CHECK(isPlausiblePosition(field, {-66.0, -48.0}));
  CHECK_FALSE(isPlausiblePosition(field, {66.01, 0.0}));
  CHECK_FALSE(isPlausiblePosition(field, {0.0, -48.01}));
  CHECK_FALSE(isPlausiblePosition(field, {1e308, 0.0}));
  CHECK(inputErrorOf([&] { checkPosition(field, {1e308, 0}, "s: ", "robots[0].pos"); }) ==
        "s: robots[0].pos: 1e+308,0 m is outside 10 x the field and its boundary (|x| <= 66, |y| <= 48 m; "
        "docs/bounds.md)");
}

TEST_CASE("a range includes its ends and names the bound it breaks", "[core][bounds]") {
  constexpr Range kDay{0.0, 86400.0};
  CHECK(kDay.contains(0.0));
  CHECK(kDay.contains(86400.0));
  CHECK_FALSE(kDay.contains(86400.5));
  CHECK_FALSE(kDay.contains(std::nan("")));
  CHECK(rangeMessage(1e5, kDay, "s") == "expected at most 86400 s, got 100000");
  CHECK(rangeMessage(-1e308, Range{-1e10, 1e10}, "s") == "expected at least -1e+10 s, got -1e+308");
  CHECK(rangeMessage(std::numeric_limits<double>::infinity(), kDay, "") == "expected a finite number, got inf");
  CHECK(inputErrorOf([&] { checkRange(1e-300, kSpeedLimitRange_mps, "m/s", "p: ", "robot.v_max"); }) ==
        "p: robot.v_max: expected at least 0.01 m/s, got 1e-300");
  CHECK(inputErrorOf([&] { checkRange(3.0, kSpeedLimitRange_mps, "m/s", "p: ", "robot.v_max"); }) == "(no error)");
}

TEST_CASE("a cap refuses more than itself, naming what is counted", "[core][bounds]") {
  CHECK(inputErrorOf([] { checkCap(2e8, kMaxSimulationSteps, "--dt: ", "steps (t-end / dt)"); }) ==
        "--dt: steps (t-end / dt): 2e+08, more than the cap of 1e+07 (docs/bounds.md)");
  CHECK(inputErrorOf([] { checkCap(1e7, kMaxSimulationSteps, "--dt: ", "steps"); }) == "(no error)");
  CHECK(inputErrorOf([] { checkCap(std::nan(""), kMaxSimulationSteps, "--dt: ", "steps"); }) != "(no error)");
}

TEST_CASE("the derived ranges agree with the table they come from", "[core][bounds]") {
  CHECK(kDecelerationRange_mps2.lo == -kAccelerationRange_mps2.hi);
  CHECK(kDecelerationRange_mps2.hi == -kAccelerationRange_mps2.lo);
  CHECK(kSpeedLimitRange_mps.hi == kMaxSpeed_mps);
  // The shortest step still moves the clock at a day: t + dt > t.
  CHECK(kMaxDuration_s + kMinTimeStep_s > kMaxDuration_s);
  // A time stamp's difference to another keeps 2 us: the spacing of doubles at 2e10 s.
  CHECK(std::nextafter(2 * kMaxTimestamp_s, 1e300) - 2 * kMaxTimestamp_s < 4e-6);
  const std::string help = boundsHelpText();
  CHECK_THAT(help, Catch::StartsWith("Bounds (docs/bounds.md): speeds <= 20 m/s"));
  CHECK_THAT(help, Catch::Contains("JSON nested <= 64 levels; inputs <= 256 MiB"));
}

}  // namespace ssl
