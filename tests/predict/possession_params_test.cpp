// Tests of the possession section (ssltool/predict/possession_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/predict/possession_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the possession section declares every member with valid defaults", "[possession][params]") {
  test::checkParamSection(possessionParamsSection());
}

}  // namespace ssl
