#include "ssltool/core/field.hpp"

#include <catch2/catch.hpp>

#include "ssltool/params/params.hpp"

namespace ssl {

TEST_CASE("Division A and B geometry follow the rules", "[core][field]") {
  // ssl-rules "playing environment" (ssl-facts.md §1e).
  const FieldGeometry a = loadParams({"A", ""}).field;
  CHECK(a.length == 12.0);
  CHECK(a.width == 9.0);
  CHECK(a.goal_width == 1.8);
  CHECK(a.defense_depth == 1.8);
  CHECK(a.defense_width == 3.6);
  CHECK(a.boundary_width_touch == 0.3);
  CHECK(a.boundary_width_goal == 0.6);
  CHECK(a.ball_radius == 0.0215);
  CHECK(a.robot_radius == 0.09);
  const FieldGeometry b = loadParams({"B", ""}).field;
  CHECK(b.length == 9.0);
  CHECK(b.width == 6.0);
  CHECK(b.goal_width == 1.0);
  CHECK(b.defense_depth == 1.0);
  CHECK(b.defense_width == 2.0);
  CHECK(b.boundary_width_goal == 0.3);
  // Playing area + boundary, Division A: (12 + 2·0.6) × (9 + 2·0.3) = 13.2 × 9.6 m.
  CHECK(a.length + 2 * a.boundary_width_goal == Approx(13.2).margin(1e-12));
  CHECK(a.width + 2 * a.boundary_width_touch == Approx(9.6).margin(1e-12));
}

TEST_CASE("field membership tests", "[core][field]") {
  const FieldGeometry a = Params::defaults().field;
  CHECK(isInsideField(a, {0, 0}));
  CHECK(isInsideField(a, {6.0, 4.5}));     // on the corner: lines belong to the field
  CHECK_FALSE(isInsideField(a, {6.01, 0}));
  CHECK(isInsideBoundary(a, {6.5, 0}));      // behind the goal line, within the 0.6 m boundary
  CHECK_FALSE(isInsideBoundary(a, {6.7, 0}));
  CHECK_FALSE(isInsideBoundary(a, {0, 4.9}));  // beyond the 0.3 m touch boundary
  CHECK(isInsideDefenseArea(a, {5.0, 1.0}));   // 1 m in front of the goal line, inside 3.6 m width
  CHECK(isInsideDefenseArea(a, {-4.2, -1.8}));  // on the corner of the other defense area
  CHECK_FALSE(isInsideDefenseArea(a, {4.1, 0}));
  CHECK_FALSE(isInsideDefenseArea(a, {5.0, 1.9}));
  const Vec2 clamped = clampToField(a, {7.0, -5.0});
  CHECK(clamped.x() == 6.0);
  CHECK(clamped.y() == -4.5);
}

}  // namespace ssl
