// Tests of the tracker section (ssltool/world/tracker_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/world/tracker_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the tracker section declares every member with valid defaults", "[world][params]") {
  test::checkParamSection(trackerParamsSection());
}

TEST_CASE("tracker noises are bounded so that the filters stay finite", "[world][params][bounds]") {
  // Noises of 1e200 gave states at [null, null] (their squares overflow); 1e-300 squares to 0.
  TrackerParams p = sectionDefaults(trackerParamsSection());
  p.ball_accel_noise = 1e200;
  CHECK_THROWS_WITH(validateSection(p, trackerParamsSection(), "--params p.json"),
                    "--params p.json: tracker.ball_accel_noise: expected at most 1000 m/s^1.5, got 1e+200");
  p = sectionDefaults(trackerParamsSection());
  p.robot_angle_noise = 1e-300;
  CHECK_THROWS_WITH(validateSection(p, trackerParamsSection(), "--params p.json"),
                    "--params p.json: tracker.robot_angle_noise: expected at least 1e-06 rad, got 1e-300");
  p = sectionDefaults(trackerParamsSection());
  p.ball_timeout = 1e6;
  CHECK_THROWS_WITH(validateSection(p, trackerParamsSection(), "x"),
                    "x: tracker.ball_timeout: expected at most 86400 s, got 1000000");
}

}  // namespace ssl
