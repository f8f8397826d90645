#include "ssltool/plot/figure.hpp"

#include <cmath>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <cairo.h>
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "support/files.hpp"
#include "support/png.hpp"
#include "support/temp_dir.hpp"

#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"

namespace ssl {
namespace {
namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) {
    ++n;
  }
  return n;
}

std::uint32_t bigEndian32(const std::string& data, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    v = (v << 8) | static_cast<unsigned char>(data[at + k]);
  }
  return v;
}

constexpr std::size_t kNx = 20, kNy = 10;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A 2 m × 1 m field whose lines run along the test heatmap's outer cell edges.
FieldGeometry smallField() {
  return FieldGeometry{.length = 2.0, .width = 1.0, .goal_width = 0.3, .goal_depth = 0.1, .defense_depth = 0.25,
                       .defense_width = 0.5, .boundary_width_touch = 0.0, .boundary_width_goal = 0.0,
                       .center_circle_radius = 0.15, .ball_radius = 0.0215, .robot_radius = 0.09};
}


/// 20×10 cells of 0.1 m from (−1, −0.5): value = i + 2j (gradient), a NaN block at i = 15..17, j = 2..4.
HeatmapFigure testHeatmap() {
  HeatmapFigure f;
  f.title = "Interception time";
  f.nx = kNx;
  f.ny = kNy;
  f.res = 0.1;
  f.x_min = -0.95;
  f.y_min = -0.45;
  f.values.resize(kNx * kNy);
  for (std::size_t j = 0; j < kNy; ++j) {
    for (std::size_t i = 0; i < kNx; ++i) {
      f.values[j * kNx + i] = static_cast<double>(i) + 2.0 * static_cast<double>(j);
    }
  }
  for (std::size_t j = 2; j <= 4; ++j) {
    for (std::size_t i = 15; i <= 17; ++i) {
      f.values[j * kNx + i] = kNaN;
    }
  }
  f.has_arrow = true;
  f.arrow_from = Vec2(-0.5, 0.0);
  f.arrow_vec = Vec2(1.5, 0.5);
  f.field = smallField();
  return f;
}

Vec2 cellCentre(const HeatmapFigure& f, std::size_t i, std::size_t j) {
  return Vec2(f.x_min + static_cast<double>(i) * f.res, f.y_min + static_cast<double>(j) * f.res);
}

using test::Png;
}  // namespace

TEST_CASE("writeHeatmapFigure writes a PNG of the figure size and no temporary", "[io][figure]") {
  const test::TempDir tmp("figure_png");
  const fs::path& dir = tmp.path();
  const fs::path path = dir / "heat.png";
  writeHeatmapFigure(testHeatmap(), path.string());
  REQUIRE(fs::exists(path));
  CHECK(entries(dir) == 1);  // the temporary was renamed, not left beside it
  const std::string data = test::readFile(path);
  REQUIRE(data.size() > 24);
  CHECK(data.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(data.substr(12, 4) == "IHDR");
  CHECK(bigEndian32(data, 16) == static_cast<std::uint32_t>(kFigureWidth));
  CHECK(bigEndian32(data, 20) == static_cast<std::uint32_t>(kFigureHeight));
  CHECK(renderHeatmapFigure(testHeatmap(), path.string()) == data);  // the bytes, not written
  CHECK(entries(dir) == 1);
}

TEST_CASE("writeHeatmapFigure writes an SVG document", "[io][figure]") {
  const test::TempDir tmp("figure_svg");
  const fs::path& dir = tmp.path();
  const fs::path path = dir / "heat.svg";
  writeHeatmapFigure(testHeatmap(), path.string());
  REQUIRE(fs::exists(path));
  CHECK(entries(dir) == 1);
  const std::string data = test::readFile(path);
  CHECK(data.rfind("<?xml", 0) == 0);
  CHECK(data.find("<svg") != std::string::npos);
  CHECK(data.find("800pt") != std::string::npos);  // figure size in points
  CHECK(data.find("</svg>") != std::string::npos);  // finished, not truncated
  // The cells: an image of one unit a cell, its data the PNG of plot/png_encoder.hpp ("iVBORw0KGgo" is
  // the PNG signature in base64).
  CHECK(data.find(fmt::format("<image id=\"image", kNx)) != std::string::npos);
  CHECK(data.find(fmt::format("width=\"{}\" height=\"{}\"", kNx, kNy)) != std::string::npos);
  CHECK(data.find("data:image/png;base64,iVBORw0KGgo") != std::string::npos);
  // renderHeatmapFigure makes it without writing (its ids count cairo's surfaces so far, process-wide).
  const std::string again = renderHeatmapFigure(testHeatmap(), path.string());
  CHECK(again.rfind("<?xml", 0) == 0);
  CHECK(again.find("data:image/png;base64,iVBORw0KGgo") != std::string::npos);
}

TEST_CASE("heatmap PNG pixels follow the colour map and leave NaN cells unpainted", "[io][figure]") {
  const test::TempDir tmp("figure_pixels");
  const fs::path& dir = tmp.path();
  const fs::path path = dir / "heat.png";
  HeatmapFigure f = testHeatmap();
  f.has_arrow = false;  // keep the overlays off the sampled cells
  writeHeatmapFigure(f, path.string());
  const Png png(path);
  REQUIRE(png.ok());
  REQUIRE(png.width() == kFigureWidth);
  REQUIRE(png.height() == kFigureHeight);

  const Vec2 smallest = heatmapFigurePosition(f, cellCentre(f, 0, 0));        // value 0
  const Vec2 largest = heatmapFigurePosition(f, cellCentre(f, kNx - 1, kNy - 1));  // value 37
  const Vec2 middle = heatmapFigurePosition(f, cellCentre(f, 10, 5));         // value 20
  const Vec2 nan_cell = heatmapFigurePosition(f, cellCentre(f, 16, 3));
  CAPTURE(smallest.transpose(), largest.transpose(), nan_cell.transpose());
  CHECK(largest.x() > smallest.x());
  CHECK(largest.y() < smallest.y());  // y up in the field is up in the figure
  CHECK(png.brightness(smallest) > png.brightness(middle));
  CHECK(png.brightness(middle) > png.brightness(largest));
  CHECK(png.brightness(largest) < 200);  // dark red (#67000d: 103 + 0 + 13)
  CHECK(png.brightness(smallest) > 700);  // near-white (#fff5f0)
  // A NaN cell is not painted: the white background shows, unlike its painted neighbour.
  const Vec2 neighbour = heatmapFigurePosition(f, cellCentre(f, 14, 3));
  CHECK(png.pixel(nan_cell) == 0xffffffffU);
  CHECK(png.pixel(nan_cell) != png.pixel(neighbour));

  // Reversed map: now the largest value is the lightest.
  f.lighter_is_smaller = false;
  writeHeatmapFigure(f, path.string());  // overwrites in place
  const Png reversed(path);
  REQUIRE(reversed.ok());
  CHECK(reversed.brightness(smallest) < reversed.brightness(largest));
}

TEST_CASE("heatmapFigurePosition keeps an equal aspect ratio", "[io][figure]") {
  const HeatmapFigure f = testHeatmap();
  const Vec2 a = heatmapFigurePosition(f, Vec2(0.0, 0.0));
  const Vec2 b = heatmapFigurePosition(f, Vec2(1.0, 0.0));
  const Vec2 c = heatmapFigurePosition(f, Vec2(0.0, 1.0));
  CHECK((b - a).norm() > 100.0);
  CHECK((b - a).norm() == Approx((c - a).norm()).epsilon(1e-12));
  CHECK(b.y() == Approx(a.y()));
  CHECK(c.x() == Approx(a.x()));
  CHECK(c.y() < a.y());
  // The whole plot lies inside the figure.
  for (const Vec2& p : {Vec2(-1.0, -0.5), Vec2(1.0, 0.5)}) {
    const Vec2 q = heatmapFigurePosition(f, p);
    CHECK(q.x() > 0.0);
    CHECK(q.x() < kFigureWidth);
    CHECK(q.y() > 0.0);
    CHECK(q.y() < kFigureHeight);
  }
}

TEST_CASE("writeHeatmapFigure rejects an unknown extension and writes nothing", "[io][figure]") {
  const test::TempDir tmp("figure_ext");
  const fs::path& dir = tmp.path();
  const fs::path path = dir / "heat.jpg";
  CHECK_THROWS_AS(writeHeatmapFigure(testHeatmap(), path.string()), InputError);
  CHECK_THROWS_WITH(writeHeatmapFigure(testHeatmap(), path.string()),
                    Catch::Contains(path.string()) && Catch::Contains("expected a .png or .svg file"));
  CHECK_THROWS_AS(writeHeatmapFigure(testHeatmap(), (dir / "heat").string()), InputError);
  CHECK_THROWS_AS(writeLinePlotFigure(LinePlotFigure{}, path.string()), InputError);
  CHECK_FALSE(fs::exists(path));
  CHECK(entries(dir) == 0);
}

TEST_CASE("writeHeatmapFigure into a missing directory throws and leaves nothing", "[io][figure]") {
  const test::TempDir tmp("figure_missing");
  const fs::path& dir = tmp.path();
  const fs::path missing = dir / "no_such_dir";
  CHECK_THROWS_AS(writeHeatmapFigure(testHeatmap(), (missing / "heat.png").string()), std::runtime_error);
  CHECK_THROWS_AS(writeHeatmapFigure(testHeatmap(), (missing / "heat.svg").string()), std::runtime_error);
  CHECK_FALSE(fs::exists(missing));
  CHECK(entries(dir) == 0);
}

TEST_CASE("writeHeatmapFigure rejects a malformed grid and writes nothing", "[io][figure]") {
  const test::TempDir tmp("figure_grid");
  const fs::path& dir = tmp.path();
  HeatmapFigure f = testHeatmap();
  f.values.pop_back();
  CHECK_THROWS_AS(writeHeatmapFigure(f, (dir / "a.png").string()), InputError);
  f = testHeatmap();
  f.res = 0.0;
  CHECK_THROWS_AS(writeHeatmapFigure(f, (dir / "b.png").string()), InputError);
  f = testHeatmap();
  f.nx = 0;
  f.values.clear();
  CHECK_THROWS_AS(writeHeatmapFigure(f, (dir / "c.svg").string()), InputError);
  CHECK(entries(dir) == 0);
}

TEST_CASE("writeHeatmapFigure draws a figure whose values are all equal or all NaN", "[io][figure]") {
  const test::TempDir tmp("figure_flat");
  const fs::path& dir = tmp.path();
  HeatmapFigure f = testHeatmap();
  std::fill(f.values.begin(), f.values.end(), 3.0);
  writeHeatmapFigure(f, (dir / "flat.png").string());
  std::fill(f.values.begin(), f.values.end(), kNaN);
  writeHeatmapFigure(f, (dir / "nan.png").string());
  const Png flat(dir / "flat.png");
  const Png nan(dir / "nan.png");
  REQUIRE(flat.ok());
  REQUIRE(nan.ok());
  const Vec2 p = heatmapFigurePosition(f, cellCentre(f, 3, 3));
  CHECK(flat.pixel(p) != 0xffffffffU);  // a mid-range colour
  CHECK(nan.pixel(p) == 0xffffffffU);
}

/// An empty heatmap (every cell NaN, so unpainted) over `field` with its boundary, at 0.1 m cells,
/// as `ssltool heatmap --full-field` lays it out.
HeatmapFigure emptyFieldHeatmap(const FieldGeometry& field) {
  HeatmapFigure f;
  const double hx = 0.5 * field.length + field.boundary_width_goal, hy = 0.5 * field.width + field.boundary_width_touch;
  f.res = 0.1;
  f.x_min = -hx;
  f.y_min = -hy;
  f.nx = static_cast<std::size_t>(std::lround(2.0 * hx / f.res)) + 1;
  f.ny = static_cast<std::size_t>(std::lround(2.0 * hy / f.res)) + 1;
  f.values.assign(f.nx * f.ny, kNaN);
  f.field = field;
  return f;
}

bool dark(std::uint32_t argb) {
  const unsigned r = (argb >> 16) & 0xffU, g = (argb >> 8) & 0xffU, b = argb & 0xffU;
  return r + g + b < 3 * 180;
}

TEST_CASE("a heatmap draws the field of its parameters: lines, defense areas, goals, centre circle",
          "[io][figure]") {
  const test::TempDir tmp("figure_heat_field");
  const fs::path& dir = tmp.path();
  for (const std::string division : {"A", "B"}) {
    CAPTURE(division);
    const FieldGeometry field = divisionField(division);
    const HeatmapFigure f = emptyFieldHeatmap(field);
    const fs::path path = dir / ("field_" + division + ".png");
    writeHeatmapFigure(f, path.string());
    const Png png(path);
    REQUIRE(png.ok());
    const double hl = 0.5 * field.length, hw = 0.5 * field.width, c45 = std::sqrt(0.5);
    // Lines (1.5 wide, dark grey) where the field parameters put them, on the white of NaN cells.
    // y = hw/2 and the like keep each sample off the centre line (y = 0) and off corners.
    const Vec2 on_lines[] = {
        {hl - field.defense_depth, 0.25 * field.defense_width},   // the defense area's front, right
        {-hl + field.defense_depth, -0.25 * field.defense_width}, // and left
        {hl - 0.5 * field.defense_depth, 0.5 * field.defense_width},  // its side
        {0.5 * hl, hw},                                           // a touch line
        {-hl, 0.5 * (0.5 * field.defense_width + hw)},            // a goal line beside the defense area
        {0.0, 0.5 * hw},                                          // the halfway line
        {0.5 * hl, 0.0},                                          // the centre line
        {c45 * field.center_circle_radius, c45 * field.center_circle_radius},  // the centre circle
        {-c45 * field.center_circle_radius, -c45 * field.center_circle_radius}};
    for (const Vec2& p : on_lines) {
      CAPTURE(p.transpose());
      CHECK(dark(png.pixel(heatmapFigurePosition(f, p))));
    }
    // The goals' backs (3 wide, near black) behind both goal lines.
    for (const double side : {-1.0, 1.0}) {
      const Vec2 back(side * (hl + field.goal_depth), 0.25 * field.goal_width);
      const std::uint32_t goal = png.pixel(heatmapFigurePosition(f, back));
      CAPTURE(side, goal);
      CHECK(((goal >> 16) & 0xffU) < 80);
    }
    // Between the lines: white (unpainted cells). Inside the defense area, and just in front of it.
    for (const Vec2& p : {Vec2(hl - 0.5 * field.defense_depth, 0.25 * field.defense_width),
                          Vec2(hl - field.defense_depth - 0.2, 0.25 * field.defense_width),
                          Vec2(0.5 * (field.center_circle_radius + hl - field.defense_depth), 0.5 * hw)}) {
      CAPTURE(p.transpose());
      CHECK(png.pixel(heatmapFigurePosition(f, p)) == 0xffffffffU);
    }
  }
  // Division B's defense area is 1 m deep: its front line at x = 3.5 m, where Division A has none.
  const HeatmapFigure a = emptyFieldHeatmap(divisionField("A"));
  const Png png_a(dir / "field_A.png");
  REQUIRE(png_a.ok());
  CHECK(png_a.pixel(heatmapFigurePosition(a, {3.5, 0.5})) == 0xffffffffU);
}

TEST_CASE("a heatmap without a field draws no lines; a field without a size is refused", "[io][figure]") {
  const test::TempDir tmp("figure_heat_no_field");
  const fs::path& dir = tmp.path();
  HeatmapFigure f = emptyFieldHeatmap(divisionField("B"));
  f.field.reset();
  writeHeatmapFigure(f, (dir / "none.png").string());
  const Png png(dir / "none.png");
  REQUIRE(png.ok());
  CHECK(png.pixel(heatmapFigurePosition(f, {3.5, 0.5})) == 0xffffffffU);  // B's defense area front
  CHECK(png.pixel(heatmapFigurePosition(f, {0.0, 1.5})) == 0xffffffffU);  // the halfway line
  f.field = FieldGeometry{};
  CHECK_THROWS_WITH(writeHeatmapFigure(f, (dir / "bad.png").string()),
                    "heatmap figure: field: expected a positive field length and width, got 0 x 0");
  CHECK_FALSE(fs::exists(dir / "bad.png"));
}

TEST_CASE("a field figure draws the field of its parameters, Division A and B", "[io][figure]") {
  const test::TempDir tmp("figure_field");
  const fs::path& dir = tmp.path();
  for (const std::string division : {"A", "B"}) {
    CAPTURE(division);
    FieldFigure f;
    f.field = divisionField(division);
    const FieldGeometry& field = f.field;
    const fs::path path = dir / ("field_" + division + ".png");
    writeFieldFigure(f, path.string());
    const Png png(path);
    REQUIRE(png.ok());
    const double hl = 0.5 * field.length, hw = 0.5 * field.width;
    // Equal aspect over the field with its boundary.
    const Vec2 corner = fieldFigurePosition(f, {hl + field.boundary_width_goal, hw + field.boundary_width_touch});
    const Vec2 far_corner = fieldFigurePosition(f, {-hl - field.boundary_width_goal, -hw - field.boundary_width_touch});
    CHECK((corner.x() - far_corner.x()) / (far_corner.y() - corner.y()) ==
          Approx((field.length + 2 * field.boundary_width_goal) / (field.width + 2 * field.boundary_width_touch))
              .epsilon(1e-12));
    const auto white = [](std::uint32_t argb) {  // a line (white at 0.9, antialiased) over the carpet
      return ((argb >> 16) & 0xffU) > 120 && (argb & 0xffU) > 120;
    };
    const auto carpet = [](std::uint32_t argb) {
      return ((argb >> 8) & 0xffU) > ((argb >> 16) & 0xffU) + 40;  // green 0x3f8f46
    };
    for (const Vec2& p : {Vec2(hl - field.defense_depth, 0.25 * field.defense_width),
                          Vec2(-hl + 0.5 * field.defense_depth, 0.5 * field.defense_width), Vec2(0.5 * hl, -hw)}) {
      CAPTURE(p.transpose());
      CHECK(white(png.pixel(fieldFigurePosition(f, p))));
    }
    const std::uint32_t goal = png.pixel(fieldFigurePosition(f, {-hl - field.goal_depth, -0.25 * field.goal_width}));
    CHECK(((goal >> 8) & 0xffU) < 60);  // 0x1a1a1a on the carpet
    CHECK(carpet(png.pixel(fieldFigurePosition(f, {hl - 0.5 * field.defense_depth, 0.25 * field.defense_width}))));
    CHECK(carpet(png.pixel(fieldFigurePosition(f, {hl - field.defense_depth - 0.2, 0.25 * field.defense_width}))));
  }
  FieldFigure no_field;
  CHECK_THROWS_WITH(writeFieldFigure(no_field, (dir / "bad.png").string()),
                    "field figure: expected a positive field length and width, got 0 x 0");
  CHECK_FALSE(fs::exists(dir / "bad.png"));
}

TEST_CASE("figureFormatOf: .png and .svg in any case, nothing else", "[io][figure]") {
  CHECK(figureFormatOf("a/b.png") == FigureFormat::kPng);
  CHECK(figureFormatOf("B.PNG") == FigureFormat::kPng);
  CHECK(figureFormatOf("x.Svg") == FigureFormat::kSvg);
  CHECK_FALSE(figureFormatOf("x.jpg"));
  CHECK_FALSE(figureFormatOf("png"));
  CHECK_FALSE(figureFormatOf("dir.png/x"));
  CHECK_FALSE(figureFormatOf(""));
}

TEST_CASE("writeLinePlotFigure writes a valid PNG and SVG", "[io][figure]") {
  const test::TempDir tmp("figure_line");
  const fs::path& dir = tmp.path();
  LinePlotFigure f;
  f.title = "Ball speed";
  f.x_label = "time [s]";
  f.y_label = "speed [m/s]";
  LineSeries a{"measured", {}, {}};
  LineSeries b{"model", {}, {}};
  for (int k = 0; k <= 50; ++k) {
    const double t = 0.05 * k;
    a.x.push_back(t);
    a.y.push_back(6.0 * std::exp(-0.5 * t) + 0.1 * std::sin(7.0 * t));
    b.x.push_back(t);
    b.y.push_back(6.0 * std::exp(-0.5 * t));
  }
  a.y[20] = kNaN;  // a gap
  f.series = {a, b};
  const fs::path png_path = dir / "line.png";
  writeLinePlotFigure(f, png_path.string());
  const std::string data = test::readFile(png_path);
  REQUIRE(data.size() > 24);
  CHECK(data.substr(0, 8) == std::string("\x89PNG\r\n\x1a\n", 8));
  CHECK(bigEndian32(data, 16) == static_cast<std::uint32_t>(kFigureWidth));
  CHECK(bigEndian32(data, 20) == static_cast<std::uint32_t>(kFigureHeight));
  const Png png(png_path);
  REQUIRE(png.ok());
  // Something besides the white background was drawn in the middle of the plot area.
  bool coloured = false;
  for (int y = 60; y < kFigureHeight - 70 && !coloured; y += 2) {
    for (int x = 90; x < kFigureWidth - 40 && !coloured; x += 2) {
      const std::uint32_t argb = png.pixel(Vec2(x, y));
      const unsigned r = (argb >> 16) & 0xffU, g = (argb >> 8) & 0xffU, bl = argb & 0xffU;
      coloured = (r > g + 60 && r > bl + 60) || (bl > r + 60);  // orange or blue line
    }
  }
  CHECK(coloured);

  writeLinePlotFigure(f, (dir / "line.svg").string());
  const std::string svg = test::readFile(dir / "line.svg");
  CHECK(svg.rfind("<?xml", 0) == 0);
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(entries(dir) == 2);

  LinePlotFigure bad = f;
  bad.series[0].y.pop_back();
  CHECK_THROWS_AS(writeLinePlotFigure(bad, (dir / "bad.png").string()), InputError);
  CHECK_FALSE(fs::exists(dir / "bad.png"));
  CHECK_NOTHROW(writeLinePlotFigure(LinePlotFigure{}, (dir / "empty.png").string()));
}

}  // namespace ssl
