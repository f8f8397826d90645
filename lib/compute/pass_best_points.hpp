// The best points of a pass, shot or dribble field (issue #18, point 2; the lineage's scheme,
// ssl-facts.md §4): the field split into areas (front / middle / back thirds along our attack,
// pass.area_rows of them from the front; left / centre / right at y = ±pass.area_side_y ×
// field.defense_width, left being the attack's left), the best cell per area, conflicts resolved
// greedily: the best of all areas' candidates is taken first and a square of side pass.exclusion_size
// around it is excluded, then the remaining areas' candidates are chosen again among the cells left.
// An area without a cell of positive score has no point. Units: m, field frame.
#pragma once

#include <string>
#include <vector>

#include "ssltool/compute/grid.hpp"
#include "ssltool/core/field.hpp"
#include "ssltool/pass/pass_cells.hpp"
#include "ssltool/pass/pass_params.hpp"

namespace ssl {

struct PassArea {
  std::string name;  ///< e.g. "front-left"
  double x_lo = 0, x_hi = 0, y_lo = 0, y_hi = 0;  ///< [m]; a cell belongs to the first area that holds it
};

/// The areas of `pass` on `field` for a team attacking towards x·attack_sign > 0, front first, each
/// row left, centre, right.
std::vector<PassArea> passAreas(const PassParams& pass, const FieldGeometry& field, double attack_sign);

struct BestPoint {
  std::string area;
  Vec2 pos = Vec2::Zero();  ///< the cell's centre [m]
  PassCellResult cell;      ///< its score and parts
};

/// The best points of `cells` (cells[j·nx + i] on `grid`), in the order they were chosen (best first).
/// @pre cells.size() = grid.cells(), exclusion_size ≥ 0.
std::vector<BestPoint> bestPoints(const GridSpec& grid, const std::vector<PassCellResult>& cells,
                                  const std::vector<PassArea>& areas, double exclusion_size);

}  // namespace ssl
