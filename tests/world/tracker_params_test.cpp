// Tests of the tracker section (ssltool/world/tracker_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/world/tracker_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the tracker section declares every member with valid defaults", "[world][params]") {
  test::checkParamSection(trackerParamsSection());
}

}  // namespace ssl
