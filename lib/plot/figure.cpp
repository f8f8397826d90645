#include "ssltool/plot/figure.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include "ssltool/core/atomic_file.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/plot/png_encoder.hpp"

namespace ssl {
namespace {

// ---------------------------------------------------------------------------------------------
// Output: a cairo surface rendered in memory, then written atomically.

/// The extension of `path`, lower-case ("" when it has none).
std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// figureFormatOf(path), required: the writers' check.
FigureFormat formatOf(const std::string& path) {
  if (const std::optional<FigureFormat> format = figureFormatOf(path)) return *format;
  throw InputError(
      fmt::format("{}: unknown figure format \"{}\": expected a .png or .svg file", path, extensionOf(path)));
}

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  try {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  } catch (const std::bad_alloc&) {
    return CAIRO_STATUS_NO_MEMORY;
  }
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

std::runtime_error cairoError(const std::string& path, cairo_status_t status) {
  return std::runtime_error(fmt::format("{}: cannot render the figure: {}", path, cairo_status_to_string(status)));
}

/// A figure being drawn: the surface of its format, a context on it, and the bytes (SVG).
class Canvas {
 public:
  Canvas(FigureFormat format, std::string path) : format_(format), path_(std::move(path)) {
    if (format_ == FigureFormat::kSvg) {
      surface_.reset(cairo_svg_surface_create_for_stream(&appendToString, &data_, kFigureWidth, kFigureHeight));
#if CAIRO_VERSION >= CAIRO_VERSION_ENCODE(1, 16, 0)
      cairo_svg_surface_set_document_unit(surface_.get(), CAIRO_SVG_UNIT_PT);
#endif
    } else {
      surface_.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kFigureWidth, kFigureHeight));
    }
    check(cairo_surface_status(surface_.get()));
    context_.reset(cairo_create(surface_.get()));
    check(cairo_status(context_.get()));
  }

  cairo_t* cr() const { return context_.get(); }
  FigureFormat format() const { return format_; }

  /// Finishes the drawing: the file's bytes.
  std::string finish() {
    check(cairo_status(context_.get()));
    context_.reset();
    if (format_ == FigureFormat::kPng) {
      cairo_surface_flush(surface_.get());
      data_ = encodePng(cairo_image_surface_get_data(surface_.get()), cairo_image_surface_get_width(surface_.get()),
                        cairo_image_surface_get_height(surface_.get()), cairo_image_surface_get_stride(surface_.get()));
    } else {
      cairo_surface_finish(surface_.get());
      check(cairo_surface_status(surface_.get()));
    }
    surface_.reset();
    return std::move(data_);
  }

  /// Finishes the drawing and writes the file atomically.
  void write() { writeFileAtomic(path_, finish()); }

 private:
  void check(cairo_status_t status) const {
    if (status != CAIRO_STATUS_SUCCESS) {
      throw cairoError(path_, status);
    }
  }

  FigureFormat format_;
  std::string path_;
  std::string data_;  // before the surface: the SVG surface writes into it until destroyed
  SurfacePtr surface_;
  ContextPtr context_;
};

// ---------------------------------------------------------------------------------------------
// Drawing helpers.

struct Rgb {
  double r, g, b;
};

constexpr Rgb hexRgb(unsigned hex) {
  return {static_cast<double>((hex >> 16) & 0xffU) / 255.0, static_cast<double>((hex >> 8) & 0xffU) / 255.0,
          static_cast<double>(hex & 0xffU) / 255.0};
}

void setColor(cairo_t* cr, const Rgb& c, double alpha = 1.0) { cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha); }

/// The sequential red map at t ∈ [0, 1]: #fff5f0 → #fc9272 → #ef3b2c → #67000d, linear in RGB.
constexpr std::array<Rgb, 4> kRedStops = {hexRgb(0xfff5f0), hexRgb(0xfc9272), hexRgb(0xef3b2c), hexRgb(0x67000d)};

Rgb redMap(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const double u = t * static_cast<double>(kRedStops.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(u), kRedStops.size() - 2);
  const double f = u - static_cast<double>(k);
  const Rgb& a = kRedStops[k];
  const Rgb& b = kRedStops[k + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

const Rgb kBlack = hexRgb(0x000000);
const Rgb kAxisGrey = hexRgb(0x333333);
const Rgb kGridGrey = hexRgb(0xe0e0e0);
constexpr double kTitleSize = 18.0;
constexpr double kLabelSize = 14.0;
constexpr double kTickSize = 12.0;
constexpr double kTickLength = 5.0;

enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

/// Selects the figures' font (sans-serif, `size`, bold or not) and returns where `text` starts from
/// its anchor, in user space, for h_align and v_align (as drawText takes them).
Vec2 selectFontAndAlign(cairo_t* cr, const std::string& text, double size, bool bold, double h_align,
                        VAlign v_align) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  double dy = 0.0;
  switch (v_align) {
    case VAlign::kTop: dy = fe.ascent; break;
    case VAlign::kMiddle: dy = 0.5 * (fe.ascent - fe.descent); break;
    case VAlign::kBaseline: dy = 0.0; break;
    case VAlign::kBottom: dy = -fe.descent; break;
  }
  return {-h_align * te.x_advance, dy};
}

/// Draws `text` anchored at (x, y): h_align 0 = left, 0.5 = centre, 1 = right of the anchor;
/// `angle` rotates it about the anchor (radians, cairo's clockwise sense: −π/2 reads upwards).
void drawText(cairo_t* cr, const std::string& text, double x, double y, double size, double h_align, VAlign v_align,
              bool bold = false, double angle = 0.0) {
  if (text.empty()) {
    return;
  }
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  const Vec2 start = selectFontAndAlign(cr, text, size, bold, h_align, v_align);
  cairo_move_to(cr, start.x(), start.y());
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

double textWidth(cairo_t* cr, const std::string& text, double size) {
  cairo_save(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t te;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_restore(cr);
  return te.x_advance;
}

void paintBackground(cairo_t* cr) {
  cairo_save(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  cairo_restore(cr);
}

/// The title, centred on the figure, its baseline at `baseline` (figure units from the top).
void drawTitle(cairo_t* cr, const std::string& title, double baseline = 36.0) {
  setColor(cr, kBlack);
  drawText(cr, title, 0.5 * kFigureWidth, baseline, kTitleSize, 0.5, VAlign::kBaseline, true);
}

// ---------------------------------------------------------------------------------------------
// The field's markings, drawn alike wherever a figure shows the field.

[[noreturn]] void failFigure(std::string_view what, std::string_view message) {
  throw InputError(fmt::format("{}: {}", what, message));
}

/// A field a figure can draw: a positive finite length and width (the parameters validate the rest).
void validateField(std::string_view what, const FieldGeometry& field) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(field.length) || !positive(field.width)) {
    failFigure(what, fmt::format("expected a positive field length and width, got {} x {}", field.length,
                                 field.width));
  }
}

/// The colours of the markings: lines, and goals (drawn thicker).
struct FieldInk {
  Rgb line;
  double line_alpha;
  Rgb goal;
};

/// The markings of `field` [m] through the layout `l` (l.px, l.py; l.scale and l.scale_y figure units
/// per metre along x and y): the field lines, the halfway and centre lines and the centre circle,
/// 1.5 wide; both defense areas and both goals (each where its size is positive), goals 3 wide.
template <class Layout>
void drawFieldMarkings(cairo_t* cr, const FieldGeometry& field, const Layout& l, const FieldInk& ink) {
  cairo_save(cr);
  setColor(cr, ink.line, ink.line_alpha);
  cairo_set_line_width(cr, 1.5);
  const double hl = 0.5 * field.length, hw = 0.5 * field.width;
  const auto rect = [&](double x0, double y0, double x1, double y1) {
    cairo_rectangle(cr, l.px(std::min(x0, x1)), l.py(std::max(y0, y1)), std::abs(x1 - x0) * l.scale,
                    std::abs(y1 - y0) * l.scale_y);
  };
  rect(-hl, -hw, hl, hw);
  cairo_move_to(cr, l.px(0.0), l.py(hw));
  cairo_line_to(cr, l.px(0.0), l.py(-hw));
  cairo_move_to(cr, l.px(-hl), l.py(0.0));
  cairo_line_to(cr, l.px(hl), l.py(0.0));
  cairo_stroke(cr);
  if (field.center_circle_radius > 0.0) {
    cairo_new_sub_path(cr);
    if (l.scale_y == l.scale) {
      cairo_arc(cr, l.px(0.0), l.py(0.0), field.center_circle_radius * l.scale, 0.0, 2.0 * std::numbers::pi);
    } else {  // an ellipse in the figure; the pen stays round (stroked after the restore)
      cairo_save(cr);
      cairo_translate(cr, l.px(0.0), l.py(0.0));
      cairo_scale(cr, 1.0, l.scale_y / l.scale);
      cairo_arc(cr, 0.0, 0.0, field.center_circle_radius * l.scale, 0.0, 2.0 * std::numbers::pi);
      cairo_restore(cr);
    }
    cairo_stroke(cr);
  }
  for (const double side : {-1.0, 1.0}) {
    if (field.defense_depth > 0.0 && field.defense_width > 0.0) {
      rect(side * hl, -0.5 * field.defense_width, side * (hl - field.defense_depth), 0.5 * field.defense_width);
      cairo_stroke(cr);
    }
    if (field.goal_width > 0.0 && field.goal_depth > 0.0) {
      const double gx = side * hl, gd = side * (hl + field.goal_depth), gw = 0.5 * field.goal_width;
      cairo_move_to(cr, l.px(gx), l.py(gw));
      cairo_line_to(cr, l.px(gd), l.py(gw));
      cairo_line_to(cr, l.px(gd), l.py(-gw));
      cairo_line_to(cr, l.px(gx), l.py(-gw));
      cairo_set_line_width(cr, 3.0);
      setColor(cr, ink.goal);
      cairo_stroke(cr);
      cairo_set_line_width(cr, 1.5);
      setColor(cr, ink.line, ink.line_alpha);
    }
  }
  cairo_restore(cr);
}

// ---------------------------------------------------------------------------------------------
// Ticks: "nice" values in 1-2-5 steps.

/// The smallest step of 1, 2 or 5 × 10^k that splits `range` into at most about `target` parts.
double niceStep(double range, double target) {
  if (!(range > 0.0) || !std::isfinite(range)) {
    return 1.0;
  }
  const double raw = range / std::max(target, 1.0);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * magnitude >= raw * (1.0 - 1e-9)) {
      return m * magnitude;
    }
  }
  return 10.0 * magnitude;
}

struct Ticks {
  double step = 1.0;
  std::vector<double> values;
};

/// The multiples of a nice step inside [lo, hi].
Ticks niceTicks(double lo, double hi, double target) {
  Ticks ticks;
  ticks.step = niceStep(hi - lo, target);
  const double eps = 1e-9 * ticks.step;
  const double first = std::ceil((lo - eps) / ticks.step);
  for (double k = first; k * ticks.step <= hi + eps && ticks.values.size() < 100; k += 1.0) {
    const double v = k * ticks.step;
    ticks.values.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return ticks;
}

std::string formatTick(double value, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return fmt::format("{:.{}f}", value, std::clamp(decimals, 0, 12));
}

/// A linear map from data to figure coordinates along one axis.
struct AxisMap {
  double lo, hi;          // data range
  double pixel_lo, pixel_hi;  // figure coordinates of lo and hi
  double operator()(double v) const { return pixel_lo + (v - lo) / (hi - lo) * (pixel_hi - pixel_lo); }
};

/// Frame, ticks, tick labels and axis labels of a plot area [x0, x1] × [y0, y1] (figure coordinates).
void drawAxes(cairo_t* cr, double x0, double y0, double x1, double y1, const AxisMap& mx, const Ticks& tx,
              const AxisMap& my, const Ticks& ty, const std::string& x_label, const std::string& y_label,
              bool grid) {
  cairo_save(cr);
  cairo_set_line_width(cr, 1.0);
  if (grid) {
    setColor(cr, kGridGrey);
    for (const double v : tx.values) {
      cairo_move_to(cr, mx(v), y0);
      cairo_line_to(cr, mx(v), y1);
    }
    for (const double v : ty.values) {
      cairo_move_to(cr, x0, my(v));
      cairo_line_to(cr, x1, my(v));
    }
    cairo_stroke(cr);
  }
  setColor(cr, kAxisGrey);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_stroke(cr);
  double max_label_width = 0.0;
  for (const double v : tx.values) {
    cairo_move_to(cr, mx(v), y1);
    cairo_line_to(cr, mx(v), y1 + kTickLength);
    cairo_stroke(cr);
    drawText(cr, formatTick(v, tx.step), mx(v), y1 + kTickLength + 3.0, kTickSize, 0.5, VAlign::kTop);
  }
  for (const double v : ty.values) {
    cairo_move_to(cr, x0, my(v));
    cairo_line_to(cr, x0 - kTickLength, my(v));
    cairo_stroke(cr);
    const std::string label = formatTick(v, ty.step);
    max_label_width = std::max(max_label_width, textWidth(cr, label, kTickSize));
    drawText(cr, label, x0 - kTickLength - 3.0, my(v), kTickSize, 1.0, VAlign::kMiddle);
  }
  setColor(cr, kBlack);
  drawText(cr, x_label, 0.5 * (x0 + x1), y1 + kTickLength + 24.0, kLabelSize, 0.5, VAlign::kTop);
  const double y_label_x = std::max(x0 - kTickLength - 10.0 - max_label_width, 22.0);
  drawText(cr, y_label, y_label_x, 0.5 * (y0 + y1), kLabelSize, 0.5, VAlign::kBottom, false, -0.5 * std::numbers::pi);
  cairo_restore(cr);
}

// ---------------------------------------------------------------------------------------------
// Heatmap.

void validate(const HeatmapFigure& f) {
  if (f.nx == 0 || f.ny == 0) {
    throw InputError(fmt::format("heatmap figure: expected a non-empty grid, got {}x{} cells", f.nx, f.ny));
  }
  if (!(f.res > 0.0) || !std::isfinite(f.res)) {
    throw InputError(fmt::format("heatmap figure: res: expected a positive cell size, got {}", f.res));
  }
  if (!std::isfinite(f.x_min) || !std::isfinite(f.y_min)) {
    throw InputError(fmt::format("heatmap figure: expected a finite grid origin, got ({}, {})", f.x_min, f.y_min));
  }
  if (f.values.size() != f.nx * f.ny) {
    throw InputError(fmt::format("heatmap figure: expected nx*ny = {} values, got {}", f.nx * f.ny, f.values.size()));
  }
  if (f.field) validateField("heatmap figure: field", *f.field);
}

/// The cell size along y [m]: y_res when set, else res.
double yRes(const HeatmapFigure& f) { return f.y_res > 0.0 ? f.y_res : f.res; }

/// The plot area of a heatmap: its data extent and where it lies in the figure (equal aspect
/// unless the figure turns it off).
struct HeatmapLayout {
  double x_lo, x_hi, y_lo, y_hi;  // data extent [m]
  double scale;                   // figure units per metre along x
  double scale_y;                 // along y: equal to scale unless equal_aspect is off
  double left, top, width, height;  // plot area in figure coordinates
  double px(double x) const { return left + (x - x_lo) * scale; }
  double py(double y) const { return top + (y_hi - y) * scale_y; }
};

constexpr double kHeatLeft = 84.0, kHeatRight = 150.0, kHeatTop = 56.0, kHeatBottom = 64.0;

HeatmapLayout heatmapLayout(const HeatmapFigure& f) {
  HeatmapLayout l{};
  l.x_lo = f.x_min - 0.5 * f.res;
  l.x_hi = f.x_min + (static_cast<double>(f.nx) - 0.5) * f.res;
  const double ry = yRes(f);
  l.y_lo = f.y_min - 0.5 * ry;
  l.y_hi = f.y_min + (static_cast<double>(f.ny) - 0.5) * ry;
  // Overlays widen the extent; a side that an overlay reaches gets a small margin, so that the
  // field lines and the arrow head stay clear of the frame.
  const double gx_lo = l.x_lo, gx_hi = l.x_hi, gy_lo = l.y_lo, gy_hi = l.y_hi;
  double ox_lo = std::numeric_limits<double>::infinity(), ox_hi = -ox_lo, oy_lo = ox_lo, oy_hi = -ox_lo;
  const auto include = [&](const Vec2& p) {
    if (p.allFinite()) {
      ox_lo = std::min(ox_lo, p.x());
      ox_hi = std::max(ox_hi, p.x());
      oy_lo = std::min(oy_lo, p.y());
      oy_hi = std::max(oy_hi, p.y());
    }
  };
  if (f.field) {
    const double hl = 0.5 * f.field->length, hw = 0.5 * f.field->width;
    include(Vec2(-hl, -hw));
    include(Vec2(hl, hw));
    if (f.field->goal_width > 0.0 && f.field->goal_depth > 0.0) {  // the goals' backs
      include(Vec2(-hl - f.field->goal_depth, -0.5 * f.field->goal_width));
      include(Vec2(hl + f.field->goal_depth, 0.5 * f.field->goal_width));
    }
  }
  if (f.has_arrow) {
    include(f.arrow_from);
    include(f.arrow_from + 0.5 * f.arrow_vec);
  }
  if (ox_lo <= ox_hi) {
    l.x_lo = std::min(l.x_lo, ox_lo);
    l.x_hi = std::max(l.x_hi, ox_hi);
    l.y_lo = std::min(l.y_lo, oy_lo);
    l.y_hi = std::max(l.y_hi, oy_hi);
    const double pad = 0.02 * std::max(l.x_hi - l.x_lo, l.y_hi - l.y_lo);
    const double near = 0.5 * pad;
    l.x_lo -= ox_lo < gx_lo + near ? pad : 0.0;
    l.x_hi += ox_hi > gx_hi - near ? pad : 0.0;
    l.y_lo -= oy_lo < gy_lo + near ? pad : 0.0;
    l.y_hi += oy_hi > gy_hi - near ? pad : 0.0;
  }
  const double avail_w = kFigureWidth - kHeatLeft - kHeatRight;
  const double avail_h = kFigureHeight - kHeatTop - kHeatBottom;
  if (f.equal_aspect) {
    l.scale = l.scale_y = std::min(avail_w / (l.x_hi - l.x_lo), avail_h / (l.y_hi - l.y_lo));
  } else {
    l.scale = avail_w / (l.x_hi - l.x_lo);
    l.scale_y = avail_h / (l.y_hi - l.y_lo);
  }
  l.width = (l.x_hi - l.x_lo) * l.scale;
  l.height = (l.y_hi - l.y_lo) * l.scale_y;
  l.left = kHeatLeft + 0.5 * (avail_w - l.width);
  l.top = kHeatTop + 0.5 * (avail_h - l.height);
  return l;
}

/// Colour range of the finite values: [min, max], or a range of 1 around them when all are equal.
std::pair<double, double> colorRange(const std::vector<double>& values) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const double v : values) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) {
    return {0.0, 1.0};
  }
  if (!(hi > lo)) {
    return {lo - 0.5, lo + 0.5};
  }
  return {lo, hi};
}

/// The cells' colours, 0xAARRGGBB, row by row from the top row (largest y); NaN cells transparent (0).
std::vector<std::uint32_t> cellColors(const HeatmapFigure& f, double c_lo, double c_hi) {
  const auto byte = [](double c) { return static_cast<std::uint32_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); };
  std::vector<std::uint32_t> argb(f.nx * f.ny);
  for (std::size_t j = 0; j < f.ny; ++j) {
    std::uint32_t* row = argb.data() + (f.ny - 1 - j) * f.nx;
    for (std::size_t i = 0; i < f.nx; ++i) {
      const double v = f.values[j * f.nx + i];
      std::uint32_t c = 0;  // transparent: not painted
      if (std::isfinite(v)) {
        double t = (v - c_lo) / (c_hi - c_lo);
        if (!f.lighter_is_smaller) {
          t = 1.0 - t;
        }
        const Rgb rgb = redMap(t);
        c = 0xff000000U | (byte(rgb.r) << 16) | (byte(rgb.g) << 8) | byte(rgb.b);
      }
      row[i] = c;
    }
  }
  return argb;
}

SurfacePtr imageSurface(int width, int height, const std::string& path) {
  SurfacePtr image(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(image.get()) != CAIRO_STATUS_SUCCESS) {
    throw cairoError(path, cairo_surface_status(image.get()));
  }
  return image;
}

/// The cells as an image of one pixel a cell (opaque and transparent pixels only, so premultiplied
/// ARGB is the colours as they are).
SurfacePtr cellImage(const HeatmapFigure& f, const std::vector<std::uint32_t>& argb, const std::string& path) {
  SurfacePtr image = imageSurface(static_cast<int>(f.nx), static_cast<int>(f.ny), path);
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  for (std::size_t r = 0; r < f.ny; ++r) {
    std::memcpy(data + static_cast<std::ptrdiff_t>(r) * stride, argb.data() + r * f.nx, f.nx * sizeof(std::uint32_t));
  }
  cairo_surface_mark_dirty(image.get());
  return image;
}

void deleteString(void* data) { delete static_cast<std::string*>(data); }

/// The cells as an image of one pixel a cell that an SVG shows as `k`×`k` pixels a cell: cairo embeds
/// the PNG attached to the surface (plot/png_encoder.hpp) in place of its pixels, and the SVG viewer
/// scales that PNG into the surface's nx × ny box.
SurfacePtr cellImageForSvg(const HeatmapFigure& f, const std::vector<std::uint32_t>& argb, std::size_t k,
                           const std::string& path) {
  SurfacePtr image = cellImage(f, argb, path);
  auto png = std::make_unique<std::string>(encodeCellPng(argb, f.nx, f.ny, k));
  const auto* bytes = reinterpret_cast<const unsigned char*>(png->data());
  const cairo_status_t status =
      cairo_surface_set_mime_data(image.get(), CAIRO_MIME_TYPE_PNG, bytes, png->size(), &deleteString, png.get());
  if (status != CAIRO_STATUS_SUCCESS) throw cairoError(path, status);
  png.release();  // cairo owns it now
  return image;
}

void drawCells(cairo_t* cr, FigureFormat format, const HeatmapFigure& f, const HeatmapLayout& l, double c_lo,
               double c_hi, const std::string& path) {
  const double gx0 = l.px(f.x_min - 0.5 * f.res);
  const double gx1 = l.px(f.x_min + (static_cast<double>(f.nx) - 0.5) * f.res);
  const double gy0 = l.py(f.y_min + (static_cast<double>(f.ny) - 0.5) * yRes(f));
  const double gy1 = l.py(f.y_min - 0.5 * yRes(f));
  const double cell = f.res * l.scale;        // figure units per cell along x
  const double cell_y = yRes(f) * l.scale_y;  // and along y
  // One image pixel per cell, scaled with the nearest filter, so cells have sharp edges. SVG viewers
  // smooth embedded images (cairo writes no image-rendering hint), so the PNG an SVG embeds shows
  // each cell as a block of 8×8 pixels (fewer if the image would pass 4096 pixels): only its rim
  // is blurred.
  const std::vector<std::uint32_t> argb = cellColors(f, c_lo, c_hi);
  const SurfacePtr image =
      format == FigureFormat::kSvg
          ? cellImageForSvg(f, argb, std::clamp<std::size_t>(4096 / std::max(f.nx, f.ny), 1, 8), path)
          : cellImage(f, argb, path);
  cairo_save(cr);
  cairo_rectangle(cr, gx0, gy0, gx1 - gx0, gy1 - gy0);
  cairo_clip(cr);
  cairo_translate(cr, gx0, gy0);
  cairo_scale(cr, cell, cell_y);
  cairo_set_source_surface(cr, image.get(), 0.0, 0.0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_pattern_set_extend(cairo_get_source(cr), CAIRO_EXTEND_PAD);
  cairo_paint(cr);
  cairo_restore(cr);
}

/// The field's markings over the cells: dark lines, read on light and dark cells alike.
void drawField(cairo_t* cr, const HeatmapFigure& f, const HeatmapLayout& l) {
  if (f.field) drawFieldMarkings(cr, *f.field, l, FieldInk{Rgb{0.15, 0.15, 0.15}, 0.9, hexRgb(0x1a1a1a)});
}

void drawMarkers(cairo_t* cr, const HeatmapFigure& f, const HeatmapLayout& l) {
  for (const HeatmapMarker& m : f.markers) {
    if (!allFinite(m.pos)) continue;
    const double x = l.px(m.pos.x()), y = l.py(m.pos.y());
    cairo_save(cr);
    cairo_new_path(cr);  // nothing joins the marker to what was drawn before
    switch (m.kind) {
      case HeatmapMarker::Kind::kOurRobot:
      case HeatmapMarker::Kind::kTheirRobot: {
        const double r = std::max(3.0, m.radius * l.scale);
        cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
        setColor(cr, m.kind == HeatmapMarker::Kind::kOurRobot ? hexRgb(0x1f4e9c) : hexRgb(0xf2c200));
        cairo_fill_preserve(cr);
        setColor(cr, kBlack);
        cairo_set_line_width(cr, 1.0);
        cairo_stroke(cr);
        break;
      }
      case HeatmapMarker::Kind::kBall:
        cairo_arc(cr, x, y, 3.5, 0, 2 * std::numbers::pi);
        setColor(cr, hexRgb(0xff7f0e));
        cairo_fill_preserve(cr);
        setColor(cr, kBlack);
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);
        break;
      case HeatmapMarker::Kind::kPoint: {
        constexpr double kArm = 6.0;
        for (const auto& [width, color] : {std::pair{4.5, hexRgb(0xffffff)}, std::pair{2.0, kBlack}}) {
          setColor(cr, color);
          cairo_set_line_width(cr, width);
          cairo_move_to(cr, x - kArm, y - kArm);
          cairo_line_to(cr, x + kArm, y + kArm);
          cairo_move_to(cr, x - kArm, y + kArm);
          cairo_line_to(cr, x + kArm, y - kArm);
          cairo_stroke(cr);
        }
        break;
      }
    }
    cairo_restore(cr);
    if (!m.label.empty()) {
      setColor(cr, kBlack);
      drawText(cr, m.label, x + 8.0, y - 8.0, 10.0, 0.0, VAlign::kBottom);
    }
  }
}

void drawArrow(cairo_t* cr, const HeatmapFigure& f, const HeatmapLayout& l) {
  if (!f.has_arrow || !f.arrow_from.allFinite()) {
    return;
  }
  cairo_save(cr);
  const double x0 = l.px(f.arrow_from.x()), y0 = l.py(f.arrow_from.y());
  const Rgb blue = hexRgb(0x1f4e9c);
  if (f.arrow_vec.allFinite() && f.arrow_vec.norm() > 1e-12) {
    // 1 m/s = 0.5 m, but at least 24 figure units long. Figure y points down.
    double dx = 0.5 * f.arrow_vec.x() * l.scale;
    double dy = -0.5 * f.arrow_vec.y() * l.scale_y;
    const double len = std::hypot(dx, dy);
    constexpr double kMinLength = 24.0;
    if (len < kMinLength) {
      dx *= kMinLength / len;
      dy *= kMinLength / len;
    }
    const double length = std::hypot(dx, dy);
    const double ux = dx / length, uy = dy / length;
    const double head = std::min(12.0, 0.5 * length);
    const double x1 = x0 + dx, y1 = y0 + dy;
    const double bx = x1 - head * ux, by = y1 - head * uy;  // base of the head
    const auto path = [&]() {
      cairo_move_to(cr, x0, y0);
      cairo_line_to(cr, bx, by);
    };
    const auto headPath = [&]() {
      cairo_move_to(cr, x1, y1);
      cairo_line_to(cr, bx - 0.45 * head * uy, by + 0.45 * head * ux);
      cairo_line_to(cr, bx + 0.45 * head * uy, by - 0.45 * head * ux);
      cairo_close_path(cr);
    };
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    // A white halo, then the arrow, so it reads on light and dark cells alike.
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_set_line_width(cr, 5.5);
    path();
    cairo_stroke(cr);
    headPath();
    cairo_stroke(cr);
    setColor(cr, blue);
    cairo_set_line_width(cr, 2.5);
    path();
    cairo_stroke(cr);
    headPath();
    cairo_fill(cr);
  }
  cairo_arc(cr, x0, y0, 5.0, 0.0, 2.0 * std::numbers::pi);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_fill_preserve(cr);
  setColor(cr, blue);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  cairo_arc(cr, x0, y0, 2.5, 0.0, 2.0 * std::numbers::pi);
  cairo_fill(cr);
  cairo_restore(cr);
}

void drawColorbar(cairo_t* cr, const HeatmapFigure& f, const HeatmapLayout& l, double c_lo, double c_hi) {
  constexpr double kGap = 18.0, kBarWidth = 18.0;
  const double height = std::min(std::max(l.height, 200.0), kFigureHeight - kHeatTop - kHeatBottom);
  const double top = std::clamp(l.top + 0.5 * (l.height - height), kHeatTop, kFigureHeight - kHeatBottom - height);
  const double x0 = l.left + l.width + kGap;
  const double bottom = top + height;
  cairo_save(cr);
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0.0, bottom, 0.0, top);  // c_lo at the bottom
  for (std::size_t k = 0; k < kRedStops.size(); ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(kRedStops.size() - 1);
    const Rgb& c = kRedStops[k];
    cairo_pattern_add_color_stop_rgb(gradient, f.lighter_is_smaller ? t : 1.0 - t, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, x0, top, kBarWidth, height);
  cairo_set_source(cr, gradient);
  cairo_fill(cr);
  cairo_pattern_destroy(gradient);
  setColor(cr, kAxisGrey);
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x0, top, kBarWidth, height);
  cairo_stroke(cr);
  const Ticks ticks = niceTicks(c_lo, c_hi, height / 60.0);
  const AxisMap map{c_lo, c_hi, bottom, top};
  double max_label_width = 0.0;
  for (const double v : ticks.values) {
    const double y = map(v);
    cairo_move_to(cr, x0 + kBarWidth, y);
    cairo_line_to(cr, x0 + kBarWidth + kTickLength, y);
    cairo_stroke(cr);
    const std::string label = formatTick(v, ticks.step);
    max_label_width = std::max(max_label_width, textWidth(cr, label, kTickSize));
    drawText(cr, label, x0 + kBarWidth + kTickLength + 3.0, y, kTickSize, 0.0, VAlign::kMiddle);
  }
  setColor(cr, kBlack);
  const double label_x = std::min(x0 + kBarWidth + kTickLength + 10.0 + max_label_width, kFigureWidth - 20.0);
  drawText(cr, f.colorbar_label, label_x, 0.5 * (top + bottom), kLabelSize, 0.5, VAlign::kTop, false, -0.5 * std::numbers::pi);
  cairo_restore(cr);
}

// ---------------------------------------------------------------------------------------------
// Line plot.

constexpr std::array<unsigned, 10> kSeriesColors = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                                    0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};

/// A nice data range around [lo, hi] (widened when empty or degenerate) and its ticks.
std::pair<AxisMap, Ticks> niceAxis(double lo, double hi, double pixel_lo, double pixel_hi, double target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0.0;
    hi = 1.0;
  } else if (!(hi - lo > 1e-12 * std::max(1.0, std::abs(lo)))) {
    const double half = lo != 0.0 ? 0.1 * std::abs(lo) : 0.5;
    lo -= half;
    hi += half;
  }
  const double step = niceStep(hi - lo, target);
  const double nice_lo = std::floor(lo / step + 1e-9) * step;
  const double nice_hi = std::ceil(hi / step - 1e-9) * step;
  return {AxisMap{nice_lo, nice_hi, pixel_lo, pixel_hi}, niceTicks(nice_lo, nice_hi, target)};
}

/// The series as lines (a lone finite point as a dot), clipped to the plot area, and their legend.
void drawSeries(cairo_t* cr, const std::vector<LineSeries>& series, const AxisMap& mx, const AxisMap& my, double x0,
                double y0, double x1, double y1) {
  cairo_save(cr);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  cairo_clip(cr);
  cairo_set_line_width(cr, 2.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (std::size_t n = 0; n < series.size(); ++n) {
    const LineSeries& s = series[n];
    setColor(cr, hexRgb(kSeriesColors[n % kSeriesColors.size()]));
    std::size_t run = 0;
    double last_x = 0.0, last_y = 0.0;
    const auto endRun = [&]() {
      cairo_stroke(cr);
      if (run == 1) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, last_x, last_y, 2.5, 0.0, 2.0 * std::numbers::pi);
        cairo_fill(cr);
      }
      run = 0;
    };
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
        endRun();
        continue;
      }
      last_x = mx(s.x[k]);
      last_y = my(s.y[k]);
      if (run == 0) {
        cairo_move_to(cr, last_x, last_y);
      } else {
        cairo_line_to(cr, last_x, last_y);
      }
      ++run;
    }
    endRun();
  }
  cairo_restore(cr);
  double legend_width = 0.0;
  std::size_t rows = 0;
  for (const LineSeries& s : series) {
    if (!s.name.empty()) {
      legend_width = std::max(legend_width, textWidth(cr, s.name, kTickSize));
      ++rows;
    }
  }
  if (rows == 0) return;
  constexpr double kRow = 18.0, kPad = 8.0, kSample = 24.0;
  const double w = legend_width + kSample + 3.0 * kPad, h = static_cast<double>(rows) * kRow + kPad;
  const double lx = x1 - 10.0 - w, ly = y0 + 10.0;
  cairo_save(cr);
  cairo_rectangle(cr, lx, ly, w, h);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.9);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.0);
  setColor(cr, hexRgb(0x999999));
  cairo_stroke(cr);
  std::size_t row = 0;
  for (std::size_t n = 0; n < series.size(); ++n) {
    if (series[n].name.empty()) continue;
    const double y = ly + 0.5 * kPad + (static_cast<double>(row) + 0.5) * kRow;
    setColor(cr, hexRgb(kSeriesColors[n % kSeriesColors.size()]));
    cairo_set_line_width(cr, 2.0);
    cairo_move_to(cr, lx + kPad, y);
    cairo_line_to(cr, lx + kPad + kSample, y);
    cairo_stroke(cr);
    setColor(cr, kBlack);
    drawText(cr, series[n].name, lx + 2.0 * kPad + kSample, y, kTickSize, 0.0, VAlign::kMiddle);
    ++row;
  }
  cairo_restore(cr);
}

void validate(const LinePlotFigure& f) {
  for (const LineSeries& s : f.series) {
    if (s.x.size() != s.y.size()) {
      throw InputError(fmt::format("line plot: series \"{}\": expected as many x as y values, got {} and {}", s.name,
                                   s.x.size(), s.y.size()));
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::optional<FigureFormat> figureFormatOf(const std::string& path) {
  const std::string ext = extensionOf(path);
  if (ext == ".png") return FigureFormat::kPng;
  if (ext == ".svg") return FigureFormat::kSvg;
  return std::nullopt;
}

Vec2 heatmapFigurePosition(const HeatmapFigure& figure, const Vec2& p_F) {
  validate(figure);
  const HeatmapLayout l = heatmapLayout(figure);
  return Vec2(l.px(p_F.x()), l.py(p_F.y()));
}

void writeHeatmapFigure(const HeatmapFigure& figure, const std::string& path) {
  writeFileAtomic(path, renderHeatmapFigure(figure, path));
}

std::string renderHeatmapFigure(const HeatmapFigure& figure, const std::string& path) {
  const FigureFormat format = formatOf(path);
  validate(figure);
  const HeatmapLayout l = heatmapLayout(figure);
  const auto [c_lo, c_hi] = colorRange(figure.values);

  Canvas canvas(format, path);
  cairo_t* cr = canvas.cr();
  paintBackground(cr);
  drawCells(cr, format, figure, l, c_lo, c_hi, path);
  drawField(cr, figure, l);
  const AxisMap mx{l.x_lo, l.x_hi, l.left, l.left + l.width};
  const AxisMap my{l.y_lo, l.y_hi, l.top + l.height, l.top};
  const Ticks tx = niceTicks(l.x_lo, l.x_hi, std::max(2.0, l.width / 80.0));
  const Ticks ty = niceTicks(l.y_lo, l.y_hi, std::max(2.0, l.height / 60.0));
  drawAxes(cr, l.left, l.top, l.left + l.width, l.top + l.height, mx, tx, my, ty, figure.x_label, figure.y_label,
           false);
  drawMarkers(cr, figure, l);
  drawArrow(cr, figure, l);
  drawColorbar(cr, figure, l, c_lo, c_hi);
  drawTitle(cr, figure.title, std::max(36.0, l.top - 16.0));  // just above the plot when it is wide
  return canvas.finish();
}

void writeLinePlotFigure(const LinePlotFigure& figure, const std::string& path) {
  const FigureFormat format = formatOf(path);
  validate(figure);

  constexpr double kLeft = 84.0, kRight = 30.0, kTop = 56.0, kBottom = 64.0;
  const double x0 = kLeft, x1 = kFigureWidth - kRight, y0 = kTop, y1 = kFigureHeight - kBottom;
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const LineSeries& s : figure.series) {
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) {
        x_lo = std::min(x_lo, s.x[k]);
        x_hi = std::max(x_hi, s.x[k]);
        y_lo = std::min(y_lo, s.y[k]);
        y_hi = std::max(y_hi, s.y[k]);
      }
    }
  }
  const auto [mx, tx] = niceAxis(x_lo, x_hi, x0, x1, (x1 - x0) / 90.0);
  const auto [my, ty] = niceAxis(y_lo, y_hi, y1, y0, (y1 - y0) / 60.0);

  Canvas canvas(format, path);
  cairo_t* cr = canvas.cr();
  paintBackground(cr);
  drawAxes(cr, x0, y0, x1, y1, mx, tx, my, ty, figure.x_label, figure.y_label, true);

  drawSeries(cr, figure.series, mx, my, x0, y0, x1, y1);
  drawTitle(cr, figure.title);
  canvas.write();
}


// ---------------------------------------------------------------------------------------------
// Field figure (robots, ball and paths on the field) and timeline strip.

namespace {

void validate(const FieldFigure& f) {
  validateField("field figure", f.field);
  for (std::size_t i = 0; i < f.robots.size(); ++i) {
    if (!allFinite(f.robots[i].pos) || !std::isfinite(f.robots[i].orientation)) {
      failFigure("field figure", fmt::format("robots[{}]: expected a finite position and orientation", i));
    }
  }
  for (std::size_t i = 0; i < f.paths.size(); ++i) {
    for (const Vec2& p : f.paths[i].points) {
      if (!allFinite(p)) failFigure("field figure", fmt::format("paths[{}]: expected finite points", i));
    }
  }
  if (f.has_ball && !allFinite(f.ball)) failFigure("field figure", "ball: expected a finite position");
}

constexpr double kFieldLeft = 64.0, kFieldRight = 24.0, kFieldTop = 78.0, kFieldBottom = 56.0;

/// The field figure's plot area: the field with its boundary at equal aspect.
struct FieldLayout {
  double x_lo, x_hi, y_lo, y_hi;    // data extent [m]
  double scale;                     // figure units per metre
  double scale_y;                   // the same along y (equal aspect)
  double left, top, width, height;  // plot area
  double px(double x) const { return left + (x - x_lo) * scale; }
  double py(double y) const { return top + (y_hi - y) * scale; }
};

FieldLayout fieldLayout(const FieldFigure& f) {
  FieldLayout l{};
  const double hx = 0.5 * f.field.length + std::max({f.field.boundary_width_goal, f.field.goal_depth, 0.0});
  const double hy = 0.5 * f.field.width + std::max(f.field.boundary_width_touch, 0.0);
  l.x_lo = -hx;
  l.x_hi = hx;
  l.y_lo = -hy;
  l.y_hi = hy;
  const double avail_w = kFigureWidth - kFieldLeft - kFieldRight;
  const double avail_h = kFigureHeight - kFieldTop - kFieldBottom;
  l.scale = l.scale_y = std::min(avail_w / (l.x_hi - l.x_lo), avail_h / (l.y_hi - l.y_lo));
  l.width = (l.x_hi - l.x_lo) * l.scale;
  l.height = (l.y_hi - l.y_lo) * l.scale;
  l.left = kFieldLeft + 0.5 * (avail_w - l.width);
  l.top = kFieldTop + 0.5 * (avail_h - l.height);
  return l;
}

const Rgb kCarpet = hexRgb(0x3f8f46);
const Rgb kWhite = hexRgb(0xffffff);

/// `text` with a dark halo, legible on the carpet and on robots alike.
void drawHaloText(cairo_t* cr, const std::string& text, double x, double y, double size, double h_align,
                  VAlign v_align) {
  if (text.empty()) return;
  cairo_save(cr);
  const Vec2 start = selectFontAndAlign(cr, text, size, true, h_align, v_align);
  cairo_move_to(cr, x + start.x(), y + start.y());
  cairo_text_path(cr, text.c_str());
  cairo_set_line_width(cr, 3.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  setColor(cr, hexRgb(0x111111), 0.85);
  cairo_stroke_preserve(cr);
  setColor(cr, kWhite);
  cairo_fill(cr);
  cairo_restore(cr);
}

/// The carpet, then the markings in white (goals dark).
void drawFieldLines(cairo_t* cr, const FieldFigure& f, const FieldLayout& l) {
  cairo_save(cr);
  setColor(cr, kCarpet);
  cairo_rectangle(cr, l.left, l.top, l.width, l.height);
  cairo_fill(cr);
  cairo_restore(cr);
  drawFieldMarkings(cr, f.field, l, FieldInk{kWhite, 0.9, hexRgb(0x1a1a1a)});
}

void drawPath(cairo_t* cr, const FieldPath& p, const FieldLayout& l) {
  if (p.points.empty()) return;
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  const auto polyline = [&]() {
    cairo_move_to(cr, l.px(p.points[0].x()), l.py(p.points[0].y()));
    for (std::size_t k = 1; k < p.points.size(); ++k) cairo_line_to(cr, l.px(p.points[k].x()), l.py(p.points[k].y()));
  };
  if (p.points.size() >= 2) {
    // A pale halo, then the line, so it reads on the carpet.
    setColor(cr, kWhite, 0.55);
    cairo_set_line_width(cr, p.width + 2.5);
    polyline();
    cairo_stroke(cr);
    if (p.dashed) {
      const double dash[] = {3.0 * p.width, 2.0 * p.width};
      cairo_set_dash(cr, dash, 2, 0.0);
    }
    setColor(cr, hexRgb(p.color));
    cairo_set_line_width(cr, p.width);
    polyline();
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  const Vec2& last = p.points.back();
  const double x1 = l.px(last.x()), y1 = l.py(last.y());
  if (p.arrow && p.points.size() >= 2) {
    const Vec2& prev = p.points[p.points.size() - 2];
    const double dx = x1 - l.px(prev.x()), dy = y1 - l.py(prev.y());
    const double len = std::hypot(dx, dy);
    if (len > 1e-9) {
      const double ux = dx / len, uy = dy / len, head = 4.0 + 2.5 * p.width;
      const double bx = x1 - head * ux, by = y1 - head * uy;
      cairo_move_to(cr, x1, y1);
      cairo_line_to(cr, bx - 0.45 * head * uy, by + 0.45 * head * ux);
      cairo_line_to(cr, bx + 0.45 * head * uy, by - 0.45 * head * ux);
      cairo_close_path(cr);
      setColor(cr, hexRgb(p.color));
      cairo_fill(cr);
    }
  }
  if (p.end_cross) {
    constexpr double kArm = 6.0;
    const auto cross = [&]() {
      cairo_move_to(cr, x1 - kArm, y1 - kArm);
      cairo_line_to(cr, x1 + kArm, y1 + kArm);
      cairo_move_to(cr, x1 - kArm, y1 + kArm);
      cairo_line_to(cr, x1 + kArm, y1 - kArm);
    };
    setColor(cr, hexRgb(0x111111), 0.9);
    cairo_set_line_width(cr, 5.0);
    cross();
    cairo_stroke(cr);
    setColor(cr, hexRgb(p.color));
    cairo_set_line_width(cr, 2.5);
    cross();
    cairo_stroke(cr);
  }
  if (p.end_label_above_left) {
    drawHaloText(cr, p.end_label, x1 - 9.0, y1 - 9.0, kTickSize, 1.0, VAlign::kBottom);
  } else {
    drawHaloText(cr, p.end_label, x1 + 9.0, y1 + 9.0, kTickSize, 0.0, VAlign::kTop);
  }
  cairo_restore(cr);
}

void drawRobot(cairo_t* cr, const FieldRobot& r, double radius_m, const FieldLayout& l) {
  const double x = l.px(r.pos.x()), y = l.py(r.pos.y());
  const double radius = std::max(radius_m * l.scale, 4.5);
  const double alpha = r.faded ? 0.4 : 1.0;
  cairo_save(cr);
  if (r.highlight) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, x, y, radius + 3.5, 0.0, 2.0 * std::numbers::pi);
    setColor(cr, kWhite);
    cairo_set_line_width(cr, 2.5);
    cairo_stroke(cr);
  }
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, radius, 0.0, 2.0 * std::numbers::pi);
  setColor(cr, hexRgb(r.fill), alpha);
  cairo_fill_preserve(cr);
  setColor(cr, hexRgb(0x111111), alpha);
  cairo_set_line_width(cr, 1.2);
  cairo_stroke(cr);
  // The dribbler: a bar across the front, perpendicular to the heading (figure y points down).
  const double ux = std::cos(r.orientation), uy = -std::sin(r.orientation);
  const double cx = x + 0.75 * radius * ux, cy = y + 0.75 * radius * uy, half = 0.6 * radius;
  cairo_move_to(cr, cx - half * uy, cy + half * ux);
  cairo_line_to(cr, cx + half * uy, cy - half * ux);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
  cairo_restore(cr);
  drawHaloText(cr, r.label, x + radius + 1.5, y - radius - 1.0, 10.0, 0.0, VAlign::kBottom);
}

/// One row of legend entries (line or disc sample, then text), centred at `y`.
void drawLegendRow(cairo_t* cr, const FieldFigure& f, double y) {
  struct Entry {
    std::string text;
    unsigned color;
    bool disc;
    bool dashed;
  };
  std::vector<Entry> entries;
  for (const FieldPath& p : f.paths) {
    if (!p.name.empty()) entries.push_back({p.name, p.color, false, p.dashed});
  }
  for (const auto& [text, color] : f.legend_discs) entries.push_back({text, color, true, false});
  if (entries.empty()) return;
  constexpr double kSample = 22.0, kGap = 6.0, kSpacing = 18.0;
  double total = 0.0;
  for (const Entry& e : entries) total += kSample + kGap + textWidth(cr, e.text, kTickSize) + kSpacing;
  total -= kSpacing;
  double x = std::max(8.0, 0.5 * (kFigureWidth - total));
  cairo_save(cr);
  for (const Entry& e : entries) {
    if (e.disc) {
      cairo_new_sub_path(cr);
      cairo_arc(cr, x + 0.5 * kSample, y, 5.5, 0.0, 2.0 * std::numbers::pi);
      setColor(cr, hexRgb(e.color));
      cairo_fill_preserve(cr);
      setColor(cr, hexRgb(0x111111));
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
    } else {
      if (e.dashed) {
        const double dash[] = {5.0, 3.0};
        cairo_set_dash(cr, dash, 2, 0.0);
      }
      setColor(cr, hexRgb(e.color));
      cairo_set_line_width(cr, 2.5);
      cairo_move_to(cr, x, y);
      cairo_line_to(cr, x + kSample, y);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
    setColor(cr, kBlack);
    drawText(cr, e.text, x + kSample + kGap, y, kTickSize, 0.0, VAlign::kMiddle);
    x += kSample + kGap + textWidth(cr, e.text, kTickSize) + kSpacing;
  }
  cairo_restore(cr);
}

void validate(const TimelineStripFigure& f) {
  for (std::size_t i = 0; i < f.intervals.size(); ++i) {
    const StripInterval& s = f.intervals[i];
    if (!std::isfinite(s.t0) || !std::isfinite(s.t1) || s.t1 < s.t0) {
      failFigure("timeline figure", fmt::format("intervals[{}]: expected finite t0 <= t1, got {} and {}", i, s.t0, s.t1));
    }
  }
  for (const LineSeries& s : f.series) {
    if (s.x.size() != s.y.size()) {
      failFigure("timeline figure", fmt::format("series \"{}\": expected as many x as y values, got {} and {}", s.name,
                                                s.x.size(), s.y.size()));
    }
  }
}

}  // namespace

Vec2 fieldFigurePosition(const FieldFigure& figure, const Vec2& p_F) {
  validate(figure);
  const FieldLayout l = fieldLayout(figure);
  return Vec2(l.px(p_F.x()), l.py(p_F.y()));
}

void writeFieldFigure(const FieldFigure& figure, const std::string& path) {
  const FigureFormat format = formatOf(path);
  validate(figure);
  const FieldLayout l = fieldLayout(figure);
  Canvas canvas(format, path);
  cairo_t* cr = canvas.cr();
  paintBackground(cr);
  drawFieldLines(cr, figure, l);
  const AxisMap mx{l.x_lo, l.x_hi, l.left, l.left + l.width};
  const AxisMap my{l.y_lo, l.y_hi, l.top + l.height, l.top};
  const Ticks tx = niceTicks(l.x_lo, l.x_hi, std::max(2.0, l.width / 70.0));
  const Ticks ty = niceTicks(l.y_lo, l.y_hi, std::max(2.0, l.height / 60.0));
  drawAxes(cr, l.left, l.top, l.left + l.width, l.top + l.height, mx, tx, my, ty, "x [m]", "y [m]", false);
  cairo_save(cr);
  cairo_rectangle(cr, l.left, l.top, l.width, l.height);
  cairo_clip(cr);
  for (const FieldPath& p : figure.paths) drawPath(cr, p, l);
  for (const FieldRobot& r : figure.robots) drawRobot(cr, r, figure.field.robot_radius, l);
  if (figure.has_ball) {
    const double bx = l.px(figure.ball.x()), by = l.py(figure.ball.y());
    cairo_new_sub_path(cr);
    cairo_arc(cr, bx, by, std::max(figure.field.ball_radius * l.scale, 3.5), 0.0, 2.0 * std::numbers::pi);
    setColor(cr, hexRgb(0xff7f0e));
    cairo_fill_preserve(cr);
    setColor(cr, hexRgb(0x111111));
    cairo_set_line_width(cr, 1.2);
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  drawTitle(cr, figure.title, 26.0);
  setColor(cr, kBlack);
  drawText(cr, figure.subtitle, 0.5 * kFigureWidth, 46.0, kTickSize, 0.5, VAlign::kBaseline);
  drawLegendRow(cr, figure, 64.0);
  canvas.write();
}

void writeTimelineStripFigure(const TimelineStripFigure& figure, const std::string& path) {
  const FigureFormat format = formatOf(path);
  validate(figure);
  constexpr double kLeft = 84.0, kRight = 30.0;
  const double x0 = kLeft, x1 = kFigureWidth - kRight;
  double t_lo = std::numeric_limits<double>::infinity(), t_hi = -t_lo, y_lo = t_lo, y_hi = -t_lo;
  for (const StripInterval& s : figure.intervals) {
    t_lo = std::min(t_lo, s.t0);
    t_hi = std::max(t_hi, s.t1);
  }
  for (const LineSeries& s : figure.series) {
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (std::isfinite(s.x[k]) && std::isfinite(s.y[k])) {
        t_lo = std::min(t_lo, s.x[k]);
        t_hi = std::max(t_hi, s.x[k]);
        y_lo = std::min(y_lo, s.y[k]);
        y_hi = std::max(y_hi, s.y[k]);
      }
    }
  }
  const bool plot = !figure.series.empty();
  // The strip under the title, its legend under it, then the line plot (or the time axis).
  const double strip_top = 56.0, strip_bottom = plot ? 100.0 : 200.0;
  const double legend_y = strip_bottom + (plot ? 18.0 : 70.0);
  const double plot_top = legend_y + 24.0, plot_bottom = kFigureHeight - 64.0;
  const auto [mx, tx] = niceAxis(t_lo, t_hi, x0, x1, (x1 - x0) / 90.0);

  Canvas canvas(format, path);
  cairo_t* cr = canvas.cr();
  paintBackground(cr);
  cairo_save(cr);
  cairo_rectangle(cr, x0, strip_top, x1 - x0, strip_bottom - strip_top);
  cairo_clip(cr);
  for (const StripInterval& s : figure.intervals) {
    // At least one figure unit wide, so that a one-frame interval still shows.
    const double a = mx(s.t0), b = std::max(mx(s.t1), a + 1.0);
    cairo_rectangle(cr, a, strip_top, b - a, strip_bottom - strip_top);
    setColor(cr, hexRgb(s.color));
    cairo_fill(cr);
  }
  cairo_restore(cr);
  const AxisMap strip_y{0.0, 1.0, strip_bottom, strip_top};
  drawAxes(cr, x0, strip_top, x1, strip_bottom, mx, plot ? Ticks{} : tx, strip_y, Ticks{}, plot ? "" : figure.x_label,
           "", false);
  setColor(cr, kBlack);
  drawText(cr, figure.strip_label, x0 - 8.0, 0.5 * (strip_top + strip_bottom), kTickSize, 1.0, VAlign::kMiddle);
  // The strip's legend: one row of colour swatches, centred.
  {
    constexpr double kSwatch = 14.0, kGap = 6.0, kSpacing = 18.0;
    double total = 0.0;
    for (const auto& [text, color] : figure.legend) total += kSwatch + kGap + textWidth(cr, text, kTickSize) + kSpacing;
    double x = std::max(8.0, 0.5 * (kFigureWidth - (total - kSpacing)));
    for (const auto& [text, color] : figure.legend) {
      cairo_rectangle(cr, x, legend_y - 0.5 * kSwatch, kSwatch, kSwatch);
      setColor(cr, hexRgb(color));
      cairo_fill_preserve(cr);
      setColor(cr, kAxisGrey);
      cairo_set_line_width(cr, 1.0);
      cairo_stroke(cr);
      setColor(cr, kBlack);
      drawText(cr, text, x + kSwatch + kGap, legend_y, kTickSize, 0.0, VAlign::kMiddle);
      x += kSwatch + kGap + textWidth(cr, text, kTickSize) + kSpacing;
    }
  }
  if (plot) {
    const auto [my, ty] = niceAxis(y_lo, y_hi, plot_bottom, plot_top, (plot_bottom - plot_top) / 60.0);
    drawAxes(cr, x0, plot_top, x1, plot_bottom, mx, tx, my, ty, figure.x_label, figure.y_label, true);
    drawSeries(cr, figure.series, mx, my, x0, plot_top, x1, plot_bottom);
  }
  drawTitle(cr, figure.title, 36.0);
  canvas.write();
}

}  // namespace ssl
