#include "ssltool/compute/pass_best_points.hpp"

#include <array>
#include <cmath>

#include "ssltool/core/error.hpp"

namespace ssl {

std::vector<PassArea> passAreas(const PassParams& pass, const FieldGeometry& field, double attack_sign) {
  const double s = attack_sign < 0 ? -1.0 : 1.0;
  const double hl = 0.5 * field.length, hw = 0.5 * field.width, b = pass.area_side_y * field.defense_width;
  const int rows = std::max(1, std::min(3, static_cast<int>(pass.area_rows)));
  constexpr std::array<const char*, 3> kRows = {"front", "middle", "back"};
  constexpr std::array<const char*, 3> kColumns = {"left", "centre", "right"};
  std::vector<PassArea> areas;
  for (int r = 0; r < rows; ++r) {
    // Along the attack: front [hl/3, hl], middle [−hl/3, hl/3], back [−hl, −hl/3] (in s·x).
    const double a_lo = hl - (r + 1) * (2.0 * hl / 3.0), a_hi = hl - r * (2.0 * hl / 3.0);
    for (int c = 0; c < 3; ++c) {
      // Left of the attack is +y for s = +1: left [b, hw], centre [−b, b], right [−hw, −b] (in s·y).
      const double l_lo = c == 0 ? b : (c == 1 ? -b : -hw), l_hi = c == 0 ? hw : (c == 1 ? b : -b);
      PassArea area;
      area.name = std::string(kRows[r]) + "-" + kColumns[c];
      area.x_lo = std::min(s * a_lo, s * a_hi);
      area.x_hi = std::max(s * a_lo, s * a_hi);
      area.y_lo = std::min(s * l_lo, s * l_hi);
      area.y_hi = std::max(s * l_lo, s * l_hi);
      areas.push_back(area);
    }
  }
  return areas;
}

std::vector<BestPoint> bestPoints(const GridSpec& grid, const std::vector<PassCellResult>& cells,
                                  const std::vector<PassArea>& areas, double exclusion_size) {
  SSL_DEMAND(cells.size() == grid.cells());
  // Each cell's area (the first that holds it), −1: none.
  std::vector<int> area_of(cells.size(), -1);
  for (std::size_t j = 0; j < grid.ny; ++j) {
    for (std::size_t i = 0; i < grid.nx; ++i) {
      const Vec2 p = grid.cellCenter(i, j);
      for (std::size_t a = 0; a < areas.size(); ++a) {
        if (p.x() >= areas[a].x_lo && p.x() <= areas[a].x_hi && p.y() >= areas[a].y_lo && p.y() <= areas[a].y_hi) {
          area_of[j * grid.nx + i] = static_cast<int>(a);
          break;
        }
      }
    }
  }
  std::vector<char> excluded(cells.size(), 0);
  std::vector<char> done(areas.size(), 0);
  std::vector<BestPoint> points;
  for (std::size_t round = 0; round < areas.size(); ++round) {
    // Every open area's best cell left; the best of them is taken (ties: the earlier area, cell).
    std::vector<std::ptrdiff_t> best(areas.size(), -1);
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const int a = area_of[k];
      if (a < 0 || done[a] || excluded[k] || !(cells[k].score > 0)) continue;
      if (best[a] < 0 || cells[k].score > cells[best[a]].score) best[a] = static_cast<std::ptrdiff_t>(k);
    }
    std::ptrdiff_t take = -1;
    std::size_t take_area = 0;
    for (std::size_t a = 0; a < areas.size(); ++a) {
      if (best[a] >= 0 && (take < 0 || cells[best[a]].score > cells[take].score)) {
        take = best[a];
        take_area = a;
      }
    }
    if (take < 0) break;  // no open area has a cell left
    const std::size_t ti = static_cast<std::size_t>(take) % grid.nx, tj = static_cast<std::size_t>(take) / grid.nx;
    BestPoint point;
    point.area = areas[take_area].name;
    point.pos = grid.cellCenter(ti, tj);
    point.cell = cells[take];
    points.push_back(point);
    done[take_area] = 1;
    const double half = 0.5 * exclusion_size;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const Vec2 p = grid.cellCenter(k % grid.nx, k / grid.nx);
      if (std::abs(p.x() - point.pos.x()) <= half && std::abs(p.y() - point.pos.y()) <= half) excluded[k] = 1;
    }
  }
  return points;
}

}  // namespace ssl
