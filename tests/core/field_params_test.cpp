// Tests of the field section (core/field_params.hpp): its declaration, both divisions' files and
// the rules between its keys.
#include "ssltool/core/field_params.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/param_loader.hpp"
#include "support/param_section_checks.hpp"

namespace ssl {

TEST_CASE("the field section declares every member; its defaults are Division A", "[core][params][field]") {
  const ParamSection<FieldGeometry>& s = fieldParamsSection();
  test::checkParamSection(s);
  CHECK(s.defaults_file == "data/params/field-a.json");
  const FieldGeometry a = sectionDefaults(s);
  CHECK(a.length == 12.0);  // the rules, Division A [1e]
  CHECK(a.width == 9.0);
}

TEST_CASE("divisionField gives A, B or a venue's file", "[core][params][field]") {
  CHECK(divisionField("a").length == 12.0);
  const FieldGeometry b = divisionField("B");
  CHECK(b.length == 9.0);  // Division B [1e]
  CHECK(b.goal_width == 1.0);
  CHECK_THROWS_WITH(divisionField(""), "--division: expected A, B or a field JSON file, got ''");
  CHECK_THROWS_WITH(divisionField("/nonexistent/f.json"),
                    "--division /nonexistent/f.json (expected A, B or a field JSON file): cannot read the file: No such file "
                    "or directory");
}

TEST_CASE("the field's keys fit in one another", "[core][params][field]") {
  FieldGeometry f = divisionField("A");
  f.defense_depth = 6.5;
  CHECK_THROWS_WITH(validateSection(f, fieldParamsSection(), "t"),
                    "t: field.defense_depth: expected at most field.length / 2 (6), got 6.5");
}

}  // namespace ssl
