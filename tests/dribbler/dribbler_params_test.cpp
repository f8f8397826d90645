// Tests of the dribbler section (ssltool/dribbler/dribbler_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/dribbler/dribbler_params.hpp"

#include <vector>

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the dribbler section declares every member with valid defaults", "[dribbler][params]") {
  test::checkParamSection(dribblerParamsSection());
}

TEST_CASE("the dribbler defaults are the paper's Table 1", "[dribbler][params]") {
  const DribblerParams d = sectionDefaults(dribblerParamsSection());
  CHECK(d.m == 0.046);
  CHECK(d.M == std::vector<double>{0.05, 0.15, 0.25});
  CHECK(d.k1 == 4000.0);
}

}  // namespace ssl
