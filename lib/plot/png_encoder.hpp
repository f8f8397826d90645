// PNG files written fast (issue #15, point 6): every figure's PNG, and the image of a heatmap's
// cells that its SVG embeds.
//
// cairo writes PNGs through libpng with zlib's default level and every row filter tried: 0.06 s of
// the 0.07 s a heatmap's 800 × 640 figure takes, and 0.8 s for the 3606 × 3606 cell image of a
// 601 × 601 map (each cell 6 × 6 pixels) that an SVG embeds. Here:
// - encodePng writes what cairo_surface_write_to_png writes, pixel for pixel (RGB when every pixel is
//   opaque, else RGBA with the alpha divided out as cairo divides it), each row's filter picked as
//   libpng picks it (the least sum of magnitudes), deflated with run-length matches only (zlib's
//   Z_RLE: three times faster than its default level, files about a quarter larger);
// - encodeCellPng filters a block image as its blocks make it: the first pixel row of a block row
//   with "Sub" (inside a cell the bytes repeat, so they filter to zeros), deflated by zlib, and the
//   k − 1 rows below it with "Up" (equal to the row above: all zeros), written here without a
//   compressor as blocks of Huffman codes made for them (RFC 1951: a run of 258 zeros in two bits),
//   so the SVG is about as small as cairo made it (+18 % for a 601 × 601 map) in a tenth of the time.
// Both: 8 bits a channel, not interlaced, one IDAT chunk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace ssl {

/// The PNG of a cairo ARGB32 image: `width` × `height` pixels, rows `stride` bytes apart, each pixel
/// a native-endian 0xAARRGGBB word with premultiplied alpha.
/// @pre width, height ≥ 1; stride ≥ 4·width. @throws std::runtime_error when zlib fails (out of memory).
std::string encodePng(const unsigned char* data, int width, int height, int stride);

/// A PNG of `nx`·k × `ny`·k pixels: cell (i, r), r counted from the top, is a block of k × k
/// pixels of colour `argb[r·nx + i]` (0xAARRGGBB, straight alpha), always RGBA.
/// @pre nx, ny, k ≥ 1; argb.size() = nx·ny; a row of nx·k pixels fits in 2^31 bytes.
/// @throws std::runtime_error when zlib fails (out of memory).
std::string encodeCellPng(std::span<const std::uint32_t> argb, std::size_t nx, std::size_t ny, std::size_t k);

}  // namespace ssl
