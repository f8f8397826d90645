// Tests of the pursuit section (ssltool/predict/pursuit_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/predict/pursuit_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the pursuit section declares every member with valid defaults", "[predict][params]") {
  test::checkParamSection(pursuitParamsSection());
}

}  // namespace ssl
