// Field geometry of the SSL rules (Division A and B), in metres, in the field frame F.
//
// F: origin at the field centre, x along the length (goal lines at x = ±length/2), y along the width
// (touch lines at y = ±width/2). The values of both divisions live in data/params/field-a.json and
// field-b.json (ssl-rules "playing environment"; ssl-facts.md §1e); a venue's field is given as a
// JSON file of the same keys. Not modelled: goal walls' thickness, line width, corner arcs.
#pragma once

#include <cmath>

#include "ssltool/core/host_device.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {

struct FieldGeometry {
  double length = 0;                ///< between the goal lines' centres [m], > 0
  double width = 0;                 ///< between the touch lines' centres [m], > 0
  double goal_width = 0;            ///< inner width of each goal [m], > 0
  double goal_depth = 0;            ///< inner depth of each goal [m], > 0
  double defense_depth = 0;         ///< defense area extent along x, from the goal line [m], > 0
  double defense_width = 0;         ///< defense area extent along y [m], > 0
  double boundary_width_touch = 0;  ///< carpet beyond each touch line [m], ≥ 0
  double boundary_width_goal = 0;   ///< carpet beyond each goal line [m], ≥ 0
  double center_circle_radius = 0;  ///< [m], > 0
  double ball_radius = 0;           ///< [m], > 0 (rules: 0.0215)
  double robot_radius = 0;          ///< assumed robot radius for distances [m], > 0 (rules: 0.09)
};

/// True when `p_F` lies on or within the field lines (the playing area, goals excluded).
SSL_HD inline bool isInsideField(const FieldGeometry& field, const Vec2& p_F) {
  return std::abs(p_F.x()) <= 0.5 * field.length && std::abs(p_F.y()) <= 0.5 * field.width;
}

/// True when `p_F` lies within the playing area plus its boundary (the run-off up to the field walls).
SSL_HD inline bool isInsideBoundary(const FieldGeometry& field, const Vec2& p_F) {
  return std::abs(p_F.x()) <= 0.5 * field.length + field.boundary_width_goal &&
         std::abs(p_F.y()) <= 0.5 * field.width + field.boundary_width_touch;
}

/// True when `p_F` lies in either defense area (on its border counts as inside).
bool isInsideDefenseArea(const FieldGeometry& field, const Vec2& p_F);

/// The point of the playing area nearest to `p_F` (itself when inside).
Vec2 clampToField(const FieldGeometry& field, const Vec2& p_F);

}  // namespace ssl
