#include "ssltool/plot/png_encoder.hpp"

#include <cairo.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

namespace ssl {
namespace {

struct Reading {
  const std::string* png;
  std::size_t at = 0;
};

cairo_status_t readFromString(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<Reading*>(closure);
  if (r->at + length > r->png->size()) return CAIRO_STATUS_READ_ERROR;
  std::copy_n(r->png->data() + r->at, length, data);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}

/// The PNG decoded by cairo (libpng): premultiplied ARGB, which is the colour as it is for the
/// opaque and the fully transparent pixels a heatmap has.
std::vector<std::uint32_t> decode(const std::string& png, int& width, int& height) {
  Reading reading{&png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(&readFromString, &reading);
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  width = cairo_image_surface_get_width(s);
  height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  std::vector<std::uint32_t> pixels;
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    pixels.insert(pixels.end(), row, row + width);
  }
  cairo_surface_destroy(s);
  return pixels;
}

cairo_status_t appendTo(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

TEST_CASE("encodePng writes the pixels cairo's PNG writer writes", "[plot][png]") {
  for (const bool opaque : {true, false}) {
    CAPTURE(opaque);
    // Lines, text-like detail, a gradient and, unless opaque, translucent and transparent pixels.
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 97, 61);
    cairo_t* cr = cairo_create(s);
    if (opaque) {
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_paint(cr);
    }
    cairo_pattern_t* gradient = cairo_pattern_create_linear(0, 0, 97, 61);
    cairo_pattern_add_color_stop_rgba(gradient, 0, 0.9, 0.2, 0.1, 1);
    cairo_pattern_add_color_stop_rgba(gradient, 1, 0.1, 0.3, 0.8, opaque ? 1 : 0.3);
    cairo_set_source(cr, gradient);
    cairo_arc(cr, 40, 30, 25, 0, 6.283);
    cairo_fill(cr);
    cairo_pattern_destroy(gradient);
    cairo_set_source_rgba(cr, 0, 0, 0, opaque ? 1 : 0.6);
    cairo_set_line_width(cr, 1.3);
    cairo_move_to(cr, 3, 58);
    cairo_line_to(cr, 94, 2);
    cairo_stroke(cr);
    cairo_destroy(cr);
    cairo_surface_flush(s);
    std::string by_cairo;
    REQUIRE(cairo_surface_write_to_png_stream(s, &appendTo, &by_cairo) == CAIRO_STATUS_SUCCESS);
    const std::string ours = encodePng(cairo_image_surface_get_data(s), 97, 61, cairo_image_surface_get_stride(s));
    cairo_surface_destroy(s);
    CHECK(ours[25] == by_cairo[25]);  // the colour type: RGB (2) when opaque, else RGBA (6)
    int w1 = 0, h1 = 0, w2 = 0, h2 = 0;
    CHECK(decode(ours, w1, h1) == decode(by_cairo, w2, h2));
    CHECK(w1 == 97);
    CHECK(h1 == 61);
  }
}

TEST_CASE("encodeCellPng: each cell a block of k x k pixels of its colour", "[plot][png]") {
  // 3 x 2 cells: opaque colours, one transparent cell (a cell without a value), equal neighbours.
  const std::vector<std::uint32_t> cells = {0xff102030, 0xffffffff, 0x00000000,  //
                                            0xff102030, 0xff102030, 0xff67000d};
  for (const std::size_t k : {1, 3, 8}) {
    CAPTURE(k);
    const std::string png = encodeCellPng(cells, 3, 2, k);
    CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
    int width = 0, height = 0;
    const std::vector<std::uint32_t> pixels = decode(png, width, height);
    REQUIRE(width == static_cast<int>(3 * k));
    REQUIRE(height == static_cast<int>(2 * k));
    std::size_t wrong = 0;
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::uint32_t expected = cells[static_cast<std::size_t>(y) / k * 3 + static_cast<std::size_t>(x) / k];
        wrong += pixels[static_cast<std::size_t>(y * width + x)] != expected ? 1 : 0;
      }
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("encodeCellPng: the zero rows' blocks at every kind of row length", "[plot][png]") {
  // A zero row is 4·nx·k − 1 zeros after its filter byte and first zero: 1·2 pixels give 7 (one
  // short match), 13·5 give 259 (a match of 258 and a literal), 601·6 give 14423 (55 matches of
  // 258 and one of 233).
  for (const auto& [nx, k] : {std::pair<std::size_t, std::size_t>{1, 2}, {13, 5}, {601, 6}, {2, 3}}) {
    CAPTURE(nx, k);
    std::vector<std::uint32_t> cells(nx * 3);
    for (std::size_t c = 0; c < cells.size(); ++c) cells[c] = 0xff000000u | static_cast<std::uint32_t>(c * 2654435761u % 0xffffff);
    const std::string png = encodeCellPng(cells, nx, 3, k);
    int width = 0, height = 0;
    const std::vector<std::uint32_t> pixels = decode(png, width, height);
    REQUIRE(width == static_cast<int>(nx * k));
    REQUIRE(height == static_cast<int>(3 * k));
    std::size_t wrong = 0;
    for (std::size_t y = 0; y < 3 * k; ++y) {
      for (std::size_t x = 0; x < nx * k; ++x) wrong += pixels[y * nx * k + x] != cells[y / k * nx + x / k] ? 1 : 0;
    }
    CHECK(wrong == 0);
  }
}

TEST_CASE("encodeCellPng: a map-sized image decodes to its cells", "[plot][png]") {
  // 601 x 601 cells at k = 6 (a 6 x 6 m map at 1 cm, as its SVG embeds it), a gradient with holes.
  const std::size_t n = 601, k = 6;
  std::vector<std::uint32_t> cells(n * n);
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t i = 0; i < n; ++i) {
      cells[r * n + i] = (r * 7 + i) % 97 == 0 ? 0u : 0xff000000u | static_cast<std::uint32_t>((r * 3) % 256 << 16 | (i % 256) << 8 | (r + i) % 256);
    }
  }
  const std::string png = encodeCellPng(cells, n, n, k);
  int width = 0, height = 0;
  const std::vector<std::uint32_t> pixels = decode(png, width, height);
  REQUIRE(width == static_cast<int>(n * k));
  REQUIRE(height == static_cast<int>(n * k));
  std::size_t wrong = 0;
  for (std::size_t y = 0; y < n * k; y += 5) {  // every 5th row and column: both rows of a block and its first
    for (std::size_t x = 0; x < n * k; x += 5) wrong += pixels[y * n * k + x] != cells[y / k * n + x / k] ? 1 : 0;
  }
  CHECK(wrong == 0);
  CHECK(png.size() < 2'000'000);  // 87 MB of pixels, compressed
}

}  // namespace ssl
