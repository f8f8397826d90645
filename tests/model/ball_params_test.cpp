// Tests of the ball section (ssltool/model/ball_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/model/ball_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the ball section declares every member with valid defaults", "[model][params]") {
  test::checkParamSection(ballParamsSection());
}

TEST_CASE("the ball defaults are TIGERs' two-phase model", "[model][params]") {
  // data/params/ball.json: TIGERs Sumatra BallParameters (ssl-facts.md §2).
  const BallParams b = sectionDefaults(ballParamsSection());
  CHECK(b.acc_slide == -3.0);
  CHECK(b.acc_roll == -0.26);
  CHECK(b.k_switch == 0.64);
}

}  // namespace ssl
