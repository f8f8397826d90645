#include "ssltool/core/field_params.hpp"

#include <fmt/format.h>

#include "ssltool/core/embedded_params.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/param_loader.hpp"

namespace ssl {
namespace {

using FieldKey = ParamKey<FieldGeometry>;
constexpr ParamRule kPositive = ParamRule::kPositive, kNonNegative = ParamRule::kNonNegative;

// Default values are the SSL rules' (ssl-facts.md §1e, in brackets).
constexpr FieldKey kKeys[] = {
    {"field.length", kPositive, kLengthRange_m, "m", "between the goal lines (rules: A 12, B 9) [1e]", &FieldGeometry::length},
    {"field.width", kPositive, kLengthRange_m, "m", "between the touch lines (rules: A 9, B 6) [1e]", &FieldGeometry::width},
    {"field.goal_width", kPositive, kLengthRange_m, "m", "goal inner width (A 1.8, B 1.0) [1e]", &FieldGeometry::goal_width},
    {"field.goal_depth", kPositive, kLengthRange_m, "m", "goal inner depth (0.18) [1e]", &FieldGeometry::goal_depth},
    {"field.defense_depth", kPositive, kLengthRange_m, "m", "defense area along x (A 1.8, B 1.0) [1e]", &FieldGeometry::defense_depth},
    {"field.defense_width", kPositive, kLengthRange_m, "m", "defense area along y (A 3.6, B 2.0) [1e]", &FieldGeometry::defense_width},
    {"field.boundary_width_touch", kNonNegative, kLengthRange_m, "m", "carpet beyond the touch lines (0.3) [1e]",
     &FieldGeometry::boundary_width_touch},
    {"field.boundary_width_goal", kNonNegative, kLengthRange_m, "m", "carpet beyond the goal lines (A 0.6, B 0.3) [1e]",
     &FieldGeometry::boundary_width_goal},
    {"field.center_circle_radius", kPositive, kLengthRange_m, "m", "centre circle radius (0.5) [1e]",
     &FieldGeometry::center_circle_radius},
    {"field.ball_radius", kPositive, kLengthRange_m, "m", "ball radius (0.0215) [1e]", &FieldGeometry::ball_radius},
    {"field.robot_radius", kPositive, kLengthRange_m, "m", "assumed robot radius (0.09) [1e]", &FieldGeometry::robot_radius},
};

// The goal and the defense area fit in the field.
void checkRelations(const FieldGeometry& f, std::string_view label) {
  const auto atMost = [&](std::string_view key, double v, std::string_view bound_key, double bound) {
    if (v > bound) {
      failParam(label, key,
                fmt::format("expected at most {} ({}), got {}", bound_key, showParamNumber(bound), showParamNumber(v)));
    }
  };
  atMost("field.goal_width", f.goal_width, "field.width", f.width);
  atMost("field.defense_width", f.defense_width, "field.width", f.width);
  atMost("field.defense_depth", f.defense_depth, "field.length / 2", 0.5 * f.length);
}

constexpr ParamSection<FieldGeometry> kSection{"field", kKeys, "data/params/field-a.json", detail::kFieldAJson,
                                               &checkRelations};

}  // namespace

const ParamSection<FieldGeometry>& fieldParamsSection() { return kSection; }

FieldGeometry divisionField(const std::string& division) {
  if (division == "A" || division == "a") return sectionDefaults(kSection);
  if (division == "B" || division == "b") {
    constexpr std::string_view kLabel = "data/params/field-b.json";
    return readSection(parseParamJson(detail::kFieldBJson, kLabel), kSection, kLabel);
  }
  if (division.empty()) {
    throw InputError("--division: expected A, B or a field JSON file, got ''");
  }
  const std::string label = fmt::format("--division {} (expected A, B or a field JSON file)", division);
  return readSection(readParamFile(division, label), kSection, label);
}

}  // namespace ssl
