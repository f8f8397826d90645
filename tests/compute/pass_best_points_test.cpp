#include "ssltool/compute/pass_best_points.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "support/property.hpp"

#include "ssltool/params/params.hpp"

namespace ssl {
namespace {

TEST_CASE("the default areas: front and middle thirds by left, centre and right") {
  const Params p = Params::defaults();
  const std::vector<PassArea> areas = passAreas(p.pass, p.field, 1.0);
  REQUIRE(areas.size() == 6);
  // Front: x in [2, 6] (a third of the 12 m length from the goal line); left: y in [1.8, 4.5].
  CHECK(areas[0].name == "front-left");
  CHECK(areas[0].x_lo == test::approx(2.0, 1e-12));
  CHECK(areas[0].x_hi == test::approx(6.0, 1e-12));
  CHECK(areas[0].y_lo == test::approx(1.8, 1e-12));
  CHECK(areas[4].name == "middle-centre");
  CHECK(areas[4].x_lo == test::approx(-2.0, 1e-12));
  CHECK(areas[4].y_hi == test::approx(1.8, 1e-12));
  // Attacking −x, the front is at x < 0 and the left at y < 0.
  const std::vector<PassArea> turned = passAreas(p.pass, p.field, -1.0);
  CHECK(turned[0].x_hi == test::approx(-2.0, 1e-12));
  CHECK(turned[0].y_hi == test::approx(-1.8, 1e-12));
  PassParams three = p.pass;
  three.area_rows = 3;
  CHECK(passAreas(three, p.field, 1.0).size() == 9);
}

TEST_CASE("best points: the best cell per area, a square excluded around each chosen one") {
  // One area pair side by side: left x in [0, 1], right x in [1, 2]; a 0.1 m grid.
  const GridSpec grid = makeGrid(0.05, 1.95, 0.05, 0.95, 0.1, "test");
  std::vector<PassCellResult> cells(grid.cells());
  auto at = [&](double x, double y) -> PassCellResult& {
    return cells[static_cast<std::size_t>(std::lround((y - 0.05) / 0.1)) * grid.nx +
                 static_cast<std::size_t>(std::lround((x - 0.05) / 0.1))];
  };
  for (auto& c : cells) c.score = 0.1;
  at(0.95, 0.55).score = 0.9;   // the best of all, in the left area, next to the border
  at(1.05, 0.55).score = 0.8;   // the right area's best, inside the first point's square
  at(1.85, 0.15).score = 0.5;   // the right area's best outside it
  at(0.25, 0.25).score = 0.0;   // infeasible cells are never chosen
  const std::vector<PassArea> areas = {{"left", 0.0, 1.0, 0.0, 1.0}, {"right", 1.0, 2.0, 0.0, 1.0}};
  const std::vector<BestPoint> points = bestPoints(grid, cells, areas, 0.5);
  REQUIRE(points.size() == 2);
  CHECK(points[0].area == "left");
  CHECK(points[0].pos.x() == test::approx(0.95, 1e-9));
  CHECK(points[0].cell.score == 0.9);
  CHECK(points[1].area == "right");
  CHECK(points[1].pos.x() == test::approx(1.85, 1e-9));
  CHECK(points[1].pos.y() == test::approx(0.15, 1e-9));
  // Without the exclusion, the right area takes its best cell beside the first point.
  const std::vector<BestPoint> close = bestPoints(grid, cells, areas, 0.0);
  CHECK(close[1].pos.x() == test::approx(1.05, 1e-9));
  // An area with nothing positive has no point.
  for (auto& c : cells) c.score = 0;
  at(0.45, 0.45).score = 0.3;
  CHECK(bestPoints(grid, cells, areas, 0.5).size() == 1);
}

}  // namespace
}  // namespace ssl
