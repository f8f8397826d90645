// Tests of the robot section (ssltool/model/robot_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/model/robot_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the robot section declares every member with valid defaults", "[model][params]") {
  test::checkParamSection(robotParamsSection());
}

TEST_CASE("the robot defaults are ZJUNlict's limits", "[model][params]") {
  // data/params/robot.json: ZJUNlict velMax, accMax (ssl-facts.md §3).
  const RobotParams r = sectionDefaults(robotParamsSection());
  CHECK(r.v_max == 3.0);
  CHECK(r.a_max == 3.5);
}

}  // namespace ssl
