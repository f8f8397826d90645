// Figures: heatmaps over the field and line plots, written as PNG or SVG (cairo).
//
// The format follows the file extension (.png or .svg, case-insensitive). A figure is
// kFigureWidth × kFigureHeight (pixels for PNG, points for SVG) on a white background. Every file
// is rendered in memory and written atomically (writeFileAtomic): a failure leaves no file behind.
// Units are SI: positions in metres; the colour bar is in the unit its label names.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace ssl {

/// Size of every figure: pixels (PNG) or points (SVG).
inline constexpr int kFigureWidth = 800;
inline constexpr int kFigureHeight = 640;

/// A scalar field over a regular grid, drawn as a heatmap with a sequential colour map.
struct HeatmapFigure {
  std::string title;  // drawn above the plot
  std::string x_label = "x [m]";
  std::string y_label = "y [m]";
  std::string colorbar_label = "time [s]";
  std::size_t nx = 0, ny = 0;   // cells along x and y
  double x_min = 0, y_min = 0;  // centre of cell (0, 0) [m]
  double res = 0;               // cell size [m]; cell (i, j) is centred on (x_min + i·res, y_min + j·y_res)
  double y_res = 0;             // cell size along y when it differs (0: res), e.g. a parameter sweep
  bool equal_aspect = true;     // off: x and y fill the plot area independently (axes in different units)
  /// nx·ny values, row-major by y: values[j·nx + i]; NaN (or ±inf) = no value, not painted.
  std::vector<double> values;
  /// Sequential red map: smallest value lightest (paper's Fig. 6), largest darkest red. False
  /// reverses it (largest lightest).
  bool lighter_is_smaller = true;
  // Optional overlays:
  /// An arrow from arrow_from along arrow_vec (e.g. ball start and velocity), drawn with 1 m/s =
  /// 0.5 m (at least 24 px long when arrow_vec is not zero), with a dot at arrow_from.
  bool has_arrow = false;
  Vec2 arrow_from = Vec2::Zero();
  Vec2 arrow_vec = Vec2::Zero();
  /// The field lines rectangle |x| ≤ L/2, |y| ≤ W/2 [m].
  bool has_field = false;
  double field_length = 0, field_width = 0;
};

/// Renders `figure` to `path` (.png or .svg).
/// @throws InputError for another extension, or a figure whose grid is malformed (nx or ny zero,
///         res not positive, values.size() ≠ nx·ny, non-finite x_min/y_min); std::runtime_error on
///         a rendering or I/O failure (e.g. a missing directory). No file is left behind then.
void writeHeatmapFigure(const HeatmapFigure& figure, const std::string& path);

/// Where the field point `p_F` [m] lands in the rendered heatmap figure: pixels (PNG) or points
/// (SVG) from the top-left corner of the figure, x right, y down. Same preconditions as
/// writeHeatmapFigure (it throws InputError for a malformed grid).
Vec2 heatmapFigurePosition(const HeatmapFigure& figure, const Vec2& p_F);

/// Line plot: several named series of (x, y) points, with axes, ticks and a legend.
struct LineSeries {
  std::string name;  // legend entry; an empty name has none
  std::vector<double> x, y;  // same length; a non-finite point breaks the line
};
struct LinePlotFigure {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
};

/// Renders `figure` to `path` (.png or .svg). Series get distinct colours (10-colour cycle).
/// @throws InputError for another extension or a series with x.size() ≠ y.size();
///         std::runtime_error on a rendering or I/O failure. No file is left behind then.
void writeLinePlotFigure(const LinePlotFigure& figure, const std::string& path);

}  // namespace ssl
