// A PNG read back with cairo, for the figure tests: its size and its pixels at figure coordinates.
#pragma once

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>

#include <catch2/catch.hpp>

#include "ssltool/core/vec2.hpp"

namespace ssl::test {

/// The channels of a 0xAARRGGBB pixel, 0..255.
inline int red(std::uint32_t argb) { return static_cast<int>((argb >> 16) & 0xffU); }
inline int green(std::uint32_t argb) { return static_cast<int>((argb >> 8) & 0xffU); }
inline int blue(std::uint32_t argb) { return static_cast<int>(argb & 0xffU); }

class Png {
 public:
  explicit Png(const std::filesystem::path& path) : surface_(cairo_image_surface_create_from_png(path.c_str())) {}
  ~Png() { cairo_surface_destroy(surface_); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;

  bool ok() const { return cairo_surface_status(surface_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_); }
  int height() const { return cairo_image_surface_get_height(surface_); }

  /// The pixel at figure coordinates `p` (pixels from the top-left corner) as 0xAARRGGBB; a point
  /// outside the image fails the test.
  std::uint32_t pixel(const Vec2& p) const {
    cairo_surface_flush(surface_);
    const int x = static_cast<int>(std::floor(p.x()));
    const int y = static_cast<int>(std::floor(p.y()));
    REQUIRE(x >= 0);
    REQUIRE(y >= 0);
    REQUIRE(x < width());
    REQUIRE(y < height());
    const unsigned char* row = cairo_image_surface_get_data(surface_) + y * cairo_image_surface_get_stride(surface_);
    std::uint32_t argb = 0;
    std::memcpy(&argb, row + 4 * x, 4);
    return argb;
  }

  /// R + G + B of the pixel at `p` (un-premultiplied; transparent counts 0).
  int brightness(const Vec2& p) const {
    const std::uint32_t argb = pixel(p);
    return red(argb) + green(argb) + blue(argb);
  }

 private:
  cairo_surface_t* surface_;
};

}  // namespace ssl::test
