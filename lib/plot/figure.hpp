// Figures: heatmaps over the field, line plots, field views with robots and timelines, written as
// PNG or SVG (cairo).
//
// The format follows the file extension (.png or .svg, case-insensitive: figureFormatOf). A figure is
// kFigureWidth × kFigureHeight (pixels for PNG, points for SVG) on a white background. Every file
// is rendered in memory and written atomically (writeFileAtomic): a failure leaves no file behind.
// PNGs, and the cells a heatmap's SVG embeds, are encoded by plot/png_encoder.hpp (fast), not by cairo.
// Units are SI: positions in metres; the colour bar is in the unit its label names. A figure that
// shows the field draws it from the caller's FieldGeometry (core/field.hpp, the field parameters):
// its lines, halfway and centre lines, centre circle, defense areas and goals.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {

/// Size of every figure: pixels (PNG) or points (SVG).
inline constexpr int kFigureWidth = 800;
inline constexpr int kFigureHeight = 640;

/// The file formats of a figure.
enum class FigureFormat { kPng, kSvg };

/// The format of the figure file `path` by its extension (.png or .svg, case-insensitive); none for
/// another extension or none. The figure writers below take the same files and no others.
std::optional<FigureFormat> figureFormatOf(const std::string& path);

/// A scalar field over a regular grid, drawn as a heatmap with a sequential colour map.
/// A point drawn over a heatmap's cells: a robot (a circle of the robot radius in its team's
/// colour), the ball (a small orange dot) or a chosen point (a black cross in a white halo), with an
/// optional label beside it.
struct HeatmapMarker {
  enum class Kind { kOurRobot, kTheirRobot, kBall, kPoint };
  Kind kind = Kind::kPoint;
  Vec2 pos = Vec2::Zero();  ///< [m]
  double radius = 0.09;     ///< a robot's radius [m]
  std::string label;
};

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
  /// The field drawn over the cells (as the field figure draws its markings, in dark lines), the
  /// view widened to hold it up to its goals; none: the cells alone.
  std::optional<FieldGeometry> field;
  /// Robots, the ball and chosen points over the cells, drawn after the field (not widening the view).
  std::vector<HeatmapMarker> markers;
};

/// Renders `figure` to `path` (.png or .svg).
/// @throws InputError for another extension, or a figure whose grid is malformed (nx or ny zero,
///         res not positive, values.size() ≠ nx·ny, non-finite x_min/y_min) or whose field has a
///         non-positive length or width; std::runtime_error on a rendering or I/O failure (e.g. a
///         missing directory). No file is left behind then.
void writeHeatmapFigure(const HeatmapFigure& figure, const std::string& path);

/// The bytes writeHeatmapFigure would write to `path` (its extension picks the format; it names the
/// figure in messages), for a caller that writes them itself (compute/heatmap_files.hpp: a map's
/// four files, committed together). @throws as writeHeatmapFigure, but writes nothing.
std::string renderHeatmapFigure(const HeatmapFigure& figure, const std::string& path);

/// Where the field point `p_F` [m] lands in the rendered heatmap figure: pixels (PNG) or points
/// (SVG) from the top-left corner of the figure, x right, y down. Same preconditions as
/// writeHeatmapFigure (it throws InputError for a malformed grid or field).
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

/// The field seen from above: its markings on the carpet, robots as circles with their dribbler, the
/// ball, and paths (polylines) with optional end markers. Equal aspect; the view is the field with
/// its boundary (and its goals, where they reach further). Colours are 0xRRGGBB.
struct FieldRobot {
  Vec2 pos = Vec2::Zero();   ///< centre [m]
  double orientation = 0;    ///< heading of its front (the dribbler, drawn as a bar) [rad]
  unsigned fill = 0x888888;  ///< body colour
  std::string label;         ///< drawn beside it (e.g. its id)
  bool highlight = false;    ///< a thick black ring (e.g. the team's best robot)
  bool faded = false;        ///< drawn pale (e.g. a goalie left out)
};
struct FieldPath {
  std::vector<Vec2> points;  ///< [m]; fewer than two points draw nothing but the end marker
  unsigned color = 0x000000;
  double width = 2.0;        ///< line width [figure units]
  bool dashed = false;
  bool arrow = false;        ///< an arrow head at the last point
  bool end_cross = false;    ///< an × at the last point (e.g. a catch point)
  std::string end_label;     ///< text beside the last point: below right of it, or above left
  bool end_label_above_left = false;
  std::string name;          ///< legend entry; empty: none
};
struct FieldFigure {
  std::string title;
  std::string subtitle;      ///< a smaller line under the title
  /// The field of the caller's parameters: markings, boundary, and the robots' and ball's radii.
  /// No defaults (all zero): a figure without a field (length or width not positive) is refused.
  FieldGeometry field;
  std::vector<FieldRobot> robots;
  bool has_ball = false;
  Vec2 ball = Vec2::Zero();  ///< [m]
  std::vector<FieldPath> paths;  ///< drawn under the robots, in order
  /// Extra legend rows without a path: (text, colour of a filled disc).
  std::vector<std::pair<std::string, unsigned>> legend_discs;
};

/// Renders `figure` to `path` (.png or .svg).
/// @throws InputError for another extension or a non-positive field length or width, or a
///         non-finite point; std::runtime_error on a rendering or I/O failure. No file is left then.
void writeFieldFigure(const FieldFigure& figure, const std::string& path);

/// Where the field point `p_F` [m] lands in the rendered field figure (figure units from the
/// top-left corner, x right, y down). @throws InputError as writeFieldFigure for the field.
Vec2 fieldFigurePosition(const FieldFigure& figure, const Vec2& p_F);

/// A timeline: a strip of coloured intervals over time (e.g. which team has the ball), and under
/// it a line plot sharing its time axis.
struct StripInterval {
  double t0 = 0, t1 = 0;     ///< [s], t0 ≤ t1
  unsigned color = 0x888888;
};
struct TimelineStripFigure {
  std::string title;
  std::string x_label = "t [s]";
  std::string strip_label;                                  ///< beside the strip
  std::vector<StripInterval> intervals;
  std::vector<std::pair<std::string, unsigned>> legend;     ///< (text, colour) of the strip
  std::string y_label;                                      ///< of the line plot
  std::vector<LineSeries> series;                           ///< empty: no line plot, the strip only
};

/// Renders `figure` to `path` (.png or .svg).
/// @throws InputError for another extension, an interval with t1 < t0 or non-finite ends, or a
///         series with x.size() ≠ y.size(); std::runtime_error on a rendering or I/O failure.
void writeTimelineStripFigure(const TimelineStripFigure& figure, const std::string& path);

}  // namespace ssl
