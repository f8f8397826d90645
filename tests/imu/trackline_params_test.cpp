// Tests of the trackline section (ssltool/imu/trackline_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/imu/trackline_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the trackline section declares every member with valid defaults", "[imu][params]") {
  test::checkParamSection(tracklineParamsSection());
}

}  // namespace ssl
