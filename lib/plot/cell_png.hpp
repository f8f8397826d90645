// The PNG of a heatmap's cells drawn as blocks of k × k pixels, encoded fast: the image a heatmap's
// SVG embeds (issue #15, point 6).
//
// cairo would encode that image itself, through libpng with every row filter tried and zlib's default
// level: 0.8 s for a 601 × 601 map at k = 6 (a 3606 × 3606 image). Here the rows are filtered as the
// blocks make them: the first pixel row of a block row with "Sub" (inside a cell the bytes repeat,
// so they filter to zeros) and the k − 1 rows below it with "Up" (equal to the row above: all
// zeros), then deflated at zlib's fastest level. The pixels are the same; only the encoding differs.
// Format: 8-bit RGBA (colour type 6), not interlaced, straight (not premultiplied) alpha.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace ssl {

/// A PNG of `nx`·k × `ny`·k pixels: cell (i, r), r counted from the top, is a block of k × k
/// pixels of colour `argb[r·nx + i]` (0xAARRGGBB, straight alpha).
/// @pre nx, ny, k ≥ 1; argb.size() = nx·ny; a row of nx·k pixels fits in 2^31 bytes.
/// @throws std::runtime_error when zlib fails (out of memory).
std::string encodeCellPng(std::span<const std::uint32_t> argb, std::size_t nx, std::size_t ny, std::size_t k);

}  // namespace ssl
