// Tests of the pass section (ssltool/pass/pass_params.hpp): its declaration (tests/support/param_section_checks.hpp) and its defaults.
#include "ssltool/pass/pass_params.hpp"

#include <catch2/catch.hpp>

#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the pass section declares every member with valid defaults", "[pass][params]") {
  test::checkParamSection(passParamsSection());
  // The paper's five seconds of holding a pass point, the lineage's 130 cm exclusion square.
  const PassParams p = sectionDefaults(passParamsSection());
  CHECK(p.hold_time == 5.0);
  CHECK(p.exclusion_size == 1.3);
}

}  // namespace ssl
