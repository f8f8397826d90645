#include "ssltool/plot/png_encoder.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "ssltool/core/error.hpp"

namespace ssl {
namespace {

constexpr unsigned char kFilterSub = 1;
constexpr unsigned char kFilterUp = 2;
constexpr std::size_t kOutChunk = std::size_t{1} << 16;

void appendBe32(std::string& out, std::uint32_t v) {
  const char b[4] = {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                     static_cast<char>(v)};
  out.append(b, 4);
}

/// Appends a PNG chunk: length, type, data, and the CRC of type and data.
void appendChunk(std::string& out, const char type[4], std::string_view data) {
  appendBe32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t crc_from = out.size();
  out.append(type, 4);
  out.append(data);
  const auto* p = reinterpret_cast<const Bytef*>(out.data() + crc_from);
  appendBe32(out, static_cast<std::uint32_t>(crc32(0L, p, static_cast<uInt>(out.size() - crc_from))));
}

/// Code lengths of a Huffman code for symbols of the given frequencies (0: unused), at most 15 bits;
/// a code of one symbol gets one bit. The tree of Huffman's algorithm: with the few symbols here
/// (at most 19 used), its depth stays far below the limit.
std::vector<int> huffmanLengths(const std::vector<std::uint64_t>& frequency) {
  struct Node {
    std::uint64_t weight;
    int left, right;  // children, -1 for a leaf
  };
  std::vector<Node> nodes;
  std::vector<int> leaf_of(frequency.size(), -1), alive;
  for (std::size_t s = 0; s < frequency.size(); ++s) {
    if (frequency[s] == 0) continue;
    leaf_of[s] = static_cast<int>(nodes.size());
    alive.push_back(static_cast<int>(nodes.size()));
    nodes.push_back({frequency[s], -1, -1});
  }
  std::vector<int> lengths(frequency.size(), 0);
  if (alive.size() == 1) {
    for (std::size_t s = 0; s < frequency.size(); ++s) lengths[s] = leaf_of[s] >= 0 ? 1 : 0;
    return lengths;
  }
  while (alive.size() > 1) {  // merge the two lightest (ties by index: deterministic)
    std::sort(alive.begin(), alive.end(), [&](int a, int b) {
      return nodes[static_cast<std::size_t>(a)].weight != nodes[static_cast<std::size_t>(b)].weight
                 ? nodes[static_cast<std::size_t>(a)].weight > nodes[static_cast<std::size_t>(b)].weight
                 : a > b;
    });
    const int a = alive.back();
    alive.pop_back();
    const int b = alive.back();
    alive.pop_back();
    alive.push_back(static_cast<int>(nodes.size()));
    nodes.push_back({nodes[static_cast<std::size_t>(a)].weight + nodes[static_cast<std::size_t>(b)].weight, a, b});
  }
  std::vector<int> depth(nodes.size(), 0);
  for (std::size_t n = nodes.size(); n-- > 0;) {  // parents come after their children
    if (nodes[n].left >= 0) {
      depth[static_cast<std::size_t>(nodes[n].left)] = depth[n] + 1;
      depth[static_cast<std::size_t>(nodes[n].right)] = depth[n] + 1;
    }
  }
  for (std::size_t s = 0; s < frequency.size(); ++s) {
    if (leaf_of[s] >= 0) lengths[s] = depth[static_cast<std::size_t>(leaf_of[s])];
  }
  SSL_DEMAND(*std::max_element(lengths.begin(), lengths.end()) <= 15);
  return lengths;
}

/// The canonical codes of `lengths` (RFC 1951, 3.2.2).
std::vector<std::uint32_t> canonicalCodes(const std::vector<int>& lengths) {
  std::uint32_t count[16] = {}, next[16] = {};
  for (const int l : lengths) {
    if (l > 0) ++count[l];
  }
  std::uint32_t code = 0;
  for (int bits = 1; bits <= 15; ++bits) {
    code = (code + count[bits - 1]) << 1;
    next[bits] = code;
  }
  std::vector<std::uint32_t> codes(lengths.size(), 0);
  for (std::size_t s = 0; s < lengths.size(); ++s) {
    if (lengths[s] > 0) codes[s] = next[lengths[s]]++;
  }
  return codes;
}

/// A length code (257..285) for a match of 3..258 bytes: the code, its extra bits and their value.
struct LengthCode {
  int symbol, extra_bits;
  std::uint32_t extra;
};
LengthCode lengthCode(std::size_t length) {
  static constexpr std::uint16_t kBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                              31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  static constexpr std::uint8_t kExtra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                              2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  int k = 28;
  while (kBase[k] > length) --k;
  return {257 + k, kExtra[k], static_cast<std::uint32_t>(length - kBase[k])};
}

/// A raw deflate stream (RFC 1951) being written into `out`: zlib's blocks for the rows that need a
/// compressor, and blocks written here for the rows that are all zeros after the "Up" filter. Each
/// part ends on a byte boundary (zlib's Z_SYNC_FLUSH, an empty stored block here) and zlib starts
/// afresh after one of ours (deflateReset), so no match reaches across the join.
class DeflateStream {
 public:
  explicit DeflateStream(std::string& out) : out_(out) {
    // Run-length matches only: the rows repeat bytes within a cell; level 6 with them is fast.
    if (deflateInit2(&zs_, Z_DEFAULT_COMPRESSION, Z_DEFLATED, -15, 9, Z_RLE) != Z_OK) {
      throw std::runtime_error("PNG encoding: cannot start zlib");
    }
  }
  ~DeflateStream() { deflateEnd(&zs_); }
  DeflateStream(const DeflateStream&) = delete;
  DeflateStream& operator=(const DeflateStream&) = delete;

  /// `n` bytes through zlib, flushed to a byte boundary.
  void compress(const unsigned char* p, std::size_t n) {
    if (reset_) {
      deflateReset(&zs_);
      reset_ = false;
    }
    zs_.next_in = const_cast<Bytef*>(p);
    zs_.avail_in = static_cast<uInt>(n);
    do {
      const std::size_t at = out_.size();
      out_.resize(at + kOutChunk);
      zs_.next_out = reinterpret_cast<Bytef*>(out_.data() + at);
      zs_.avail_out = static_cast<uInt>(kOutChunk);
      if (deflate(&zs_, Z_SYNC_FLUSH) == Z_STREAM_ERROR) throw std::runtime_error("PNG encoding: zlib failed");
      out_.resize(at + kOutChunk - zs_.avail_out);
    } while (zs_.avail_out == 0);
  }

  /// `rows` rows of `row_bytes` (≥ 3) bytes each: the filter byte `filter` (below 256 − 2), then
  /// zeros. One block of dynamic Huffman codes (RFC 1951, 3.2.7) made for these rows: per row the
  /// filter byte and a zero as literals, the other zeros as matches at distance 1, 258 bytes each
  /// in one bit.
  void zeroRows(unsigned char filter, std::size_t row_bytes, std::size_t rows) {
    const std::size_t zeros = row_bytes - 2, full = zeros / 258, rest = zeros % 258;
    const LengthCode tail = lengthCode(rest >= 3 ? rest : 3);
    // The literal/length alphabet up to code 285, and its uses in the block.
    std::vector<std::uint64_t> frequency(286, 0);
    frequency[filter] += rows;
    frequency[0] += rows * (1 + (rest < 3 ? rest : 0));
    frequency[285] += rows * full;
    if (rest >= 3) frequency[static_cast<std::size_t>(tail.symbol)] += rows;
    frequency[256] = 1;  // the end of the block
    const std::vector<int> lengths = huffmanLengths(frequency);
    const std::vector<std::uint32_t> codes = canonicalCodes(lengths);
    const auto put = [&](std::size_t symbol) { putHuffman(codes[symbol], lengths[symbol]); };

    putBits(0b100, 3);  // not the last block; type 2, dynamic codes
    writeCodeLengths(lengths);
    for (std::size_t r = 0; r < rows; ++r) {
      put(filter);
      put(0);
      for (std::size_t m = 0; m < full; ++m) {
        put(285);  // 258 bytes, no extra bits
        putBits(0, 1);  // distance code 0 (one bit: the only distance code): distance 1
      }
      if (rest >= 3) {
        put(static_cast<std::size_t>(tail.symbol));
        putBits(tail.extra, tail.extra_bits);
        putBits(0, 1);
      } else {
        for (std::size_t z = 0; z < rest; ++z) put(0);
      }
    }
    put(256);
    // An empty stored block brings the stream to a byte boundary for zlib's next part.
    putBits(0b000, 3);
    if (bit_count_ > 0) putBits(0, 8 - bit_count_);
    out_.append("\x00\x00\xff\xff", 4);
    reset_ = true;
  }

  /// The last block: empty, fixed codes.
  void finish() {
    putBits(0b011, 3);  // the last block, type 1
    putHuffman(0, 7);   // end of block: code 256, seven zero bits
    if (bit_count_ > 0) putBits(0, 8 - bit_count_);
  }

 private:
  /// The header of a dynamic block after its type: the literal/length code lengths `lengths` (286)
  /// and one distance code of one bit, run-length coded with the code length alphabet (3.2.7).
  void writeCodeLengths(const std::vector<int>& lengths) {
    std::vector<int> all(lengths);
    all.push_back(1);  // distance code 0
    // (symbol, extra bits, their value): 0..15 a length, 17 a run of 3..10 zeros, 18 of 11..138.
    struct Item {
      int symbol, extra_bits;
      std::uint32_t extra;
    };
    std::vector<Item> items;
    for (std::size_t i = 0; i < all.size();) {
      std::size_t run = 1;
      while (all[i] == 0 && i + run < all.size() && all[i + run] == 0 && run < 138) ++run;
      if (all[i] == 0 && run >= 11) {
        items.push_back({18, 7, static_cast<std::uint32_t>(run - 11)});
      } else if (all[i] == 0 && run >= 3) {
        items.push_back({17, 3, static_cast<std::uint32_t>(run - 3)});
      } else {
        run = 1;
        items.push_back({all[i], 0, 0});
      }
      i += run;
    }
    std::vector<std::uint64_t> frequency(19, 0);
    for (const Item& item : items) ++frequency[static_cast<std::size_t>(item.symbol)];
    std::vector<int> cl_lengths = huffmanLengths(frequency);
    if (std::count_if(cl_lengths.begin(), cl_lengths.end(), [](int l) { return l > 0; }) == 1) {
      // One symbol would be an incomplete code, which inflate refuses here: give it a partner.
      cl_lengths[cl_lengths[0] > 0 ? 1 : 0] = 1;
    }
    const std::vector<std::uint32_t> cl_codes = canonicalCodes(cl_lengths);
    static constexpr int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    int count = 19;
    while (count > 4 && cl_lengths[static_cast<std::size_t>(kOrder[count - 1])] == 0) --count;
    putBits(286 - 257, 5);  // HLIT: codes 0..285
    putBits(1 - 1, 5);      // HDIST: one distance code
    putBits(static_cast<std::uint32_t>(count - 4), 4);
    for (int k = 0; k < count; ++k) putBits(static_cast<std::uint32_t>(cl_lengths[static_cast<std::size_t>(kOrder[k])]), 3);
    for (const Item& item : items) {
      putHuffman(cl_codes[static_cast<std::size_t>(item.symbol)], cl_lengths[static_cast<std::size_t>(item.symbol)]);
      putBits(item.extra, item.extra_bits);
    }
  }

  /// `count` (0..16) bits of `value`, low bit first (the order of headers and extra bits).
  void putBits(std::uint32_t value, int count) {
    bits_ |= static_cast<std::uint64_t>(value) << bit_count_;
    bit_count_ += count;
    while (bit_count_ >= 8) {
      out_ += static_cast<char>(bits_ & 0xffU);
      bits_ >>= 8;
      bit_count_ -= 8;
    }
  }
  /// A Huffman code of `length` bits, its highest bit first.
  void putHuffman(std::uint32_t code, int length) {
    std::uint32_t reversed = 0;
    for (int b = 0; b < length; ++b) reversed |= ((code >> b) & 1U) << (length - 1 - b);
    putBits(reversed, length);
  }

  std::string& out_;
  z_stream zs_{};
  bool reset_ = false;
  std::uint64_t bits_ = 0;  // bits not yet written, low first
  int bit_count_ = 0;
};

/// The zlib stream (RFC 1950) of `data`, run-length matches only: as small as zlib's level 3 on
/// filtered figure rows, three times faster than its default level.
std::string zlibCompress(const std::vector<unsigned char>& data) {
  z_stream zs{};
  if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15, 9, Z_RLE) != Z_OK) {
    throw std::runtime_error("PNG encoding: cannot start zlib");
  }
  std::string out(deflateBound(&zs, static_cast<uLong>(data.size())), '\0');
  zs.next_in = const_cast<Bytef*>(data.data());
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  const int ret = deflate(&zs, Z_FINISH);
  out.resize(out.size() - zs.avail_out);
  deflateEnd(&zs);
  if (ret != Z_STREAM_END) throw std::runtime_error("PNG encoding: zlib failed");
  return out;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

std::string encodePng(const unsigned char* data, int width, int height, int stride) {
  SSL_DEMAND(width >= 1 && height >= 1);
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  const auto pixel = [&](std::size_t x, std::size_t y) {
    std::uint32_t v;
    std::memcpy(&v, data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4);
    return v;
  };
  bool opaque = true;
  for (std::size_t y = 0; y < h && opaque; ++y) {
    for (std::size_t x = 0; x < w; ++x) opaque = opaque && (pixel(x, y) >> 24) == 0xffU;
  }
  const std::size_t bpp = opaque ? 3 : 4, row = bpp * w;
  // The rows as bytes: R, G, B (, A), the alpha divided out as cairo's PNG writer does.
  std::vector<unsigned char> raw(row * h);
  for (std::size_t y = 0; y < h; ++y) {
    unsigned char* p = raw.data() + y * row;
    for (std::size_t x = 0; x < w; ++x, p += bpp) {
      const std::uint32_t v = pixel(x, y);
      const std::uint32_t a = v >> 24;
      std::uint32_t c[3] = {(v >> 16) & 0xffU, (v >> 8) & 0xffU, v & 0xffU};
      if (a != 0xffU) {
        for (std::uint32_t& k : c) k = a == 0 ? 0 : (k * 255 + a / 2) / a;
      }
      p[0] = static_cast<unsigned char>(c[0]);
      p[1] = static_cast<unsigned char>(c[1]);
      p[2] = static_cast<unsigned char>(c[2]);
      if (bpp == 4) p[3] = static_cast<unsigned char>(a);
    }
  }
  // Each row's filter: the one whose bytes, read as signed, sum to the least magnitude (libpng's
  // heuristic) among None, Sub, Up, Average and Paeth.
  std::vector<unsigned char> filtered((row + 1) * h);
  std::vector<unsigned char> candidate[5];
  for (auto& c : candidate) c.resize(row);
  const std::vector<unsigned char> zeros(row, 0);
  for (std::size_t y = 0; y < h; ++y) {
    const unsigned char* cur = raw.data() + y * row;
    const unsigned char* up = y > 0 ? cur - row : zeros.data();
    std::uint64_t best_cost = ~std::uint64_t{0};
    int best = 0;
    for (int f = 0; f < 5; ++f) {
      unsigned char* out = candidate[f].data();
      std::uint64_t cost = 0;
      for (std::size_t i = 0; i < row; ++i) {
        const int a = i >= bpp ? cur[i - bpp] : 0, b = up[i], c = i >= bpp ? up[i - bpp] : 0;
        const int predicted = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : f == 3 ? (a + b) / 2 : paeth(a, b, c);
        out[i] = static_cast<unsigned char>(cur[i] - predicted);
        cost += static_cast<std::uint64_t>(std::abs(static_cast<int>(static_cast<signed char>(out[i]))));
      }
      if (cost < best_cost) {
        best_cost = cost;
        best = f;
      }
    }
    filtered[y * (row + 1)] = static_cast<unsigned char>(best);
    std::memcpy(filtered.data() + y * (row + 1) + 1, candidate[best].data(), row);
  }
  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  appendBe32(header, static_cast<std::uint32_t>(w));
  appendBe32(header, static_cast<std::uint32_t>(h));
  header += opaque ? std::string("\x08\x02\x00\x00\x00", 5) : std::string("\x08\x06\x00\x00\x00", 5);
  appendChunk(png, "IHDR", header);
  appendChunk(png, "IDAT", zlibCompress(filtered));
  appendChunk(png, "IEND", "");
  return png;
}

std::string encodeCellPng(std::span<const std::uint32_t> argb, std::size_t nx, std::size_t ny, std::size_t k) {
  SSL_DEMAND(nx >= 1 && ny >= 1 && k >= 1 && argb.size() == nx * ny);
  const std::size_t width = nx * k, height = ny * k;
  const std::size_t row_bytes = 1 + 4 * width;  // the filter byte, then RGBA
  SSL_DEMAND(row_bytes < (std::size_t{1} << 31));

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  appendBe32(header, static_cast<std::uint32_t>(width));
  appendBe32(header, static_cast<std::uint32_t>(height));
  header += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, adaptive filters, no interlace
  appendChunk(png, "IHDR", header);

  // The zlib stream (RFC 1950): its header, the deflate data, the Adler-32 of the filtered rows.
  std::string z("\x78\x01", 2);
  std::vector<unsigned char> sub(row_bytes), up(row_bytes, 0);
  sub[0] = kFilterSub;
  up[0] = kFilterUp;
  const uLong up_adler = adler32(adler32(0L, nullptr, 0), up.data(), static_cast<uInt>(row_bytes));
  uLong adler = adler32(0L, nullptr, 0);
  DeflateStream deflate(z);
  for (std::size_t r = 0; r < ny; ++r) {
    // The block row's first pixel row, "Sub": each byte minus the one a pixel to its left (0 left
    // of the first), so a cell's bytes after its first pixel are zeros.
    std::uint32_t left = 0;
    unsigned char* p = sub.data() + 1;
    for (std::size_t i = 0; i < nx; ++i) {
      const std::uint32_t c = argb[r * nx + i];
      const std::uint32_t shifts[4] = {16, 8, 0, 24};  // R, G, B, A of 0xAARRGGBB
      for (int b = 0; b < 4; ++b) {
        p[b] = static_cast<unsigned char>(((c >> shifts[b]) & 0xffU) - ((left >> shifts[b]) & 0xffU));
      }
      std::memset(p + 4, 0, 4 * (k - 1));
      p += 4 * k;
      left = c;
    }
    deflate.compress(sub.data(), row_bytes);
    adler = adler32(adler, sub.data(), static_cast<uInt>(row_bytes));
    // The k - 1 rows below, "Up": equal to the row above, all zeros.
    if (k > 1) {
      deflate.zeroRows(kFilterUp, row_bytes, k - 1);
      for (std::size_t s = 1; s < k; ++s) adler = adler32_combine(adler, up_adler, static_cast<z_off_t>(row_bytes));
    }
  }
  deflate.finish();
  appendBe32(z, static_cast<std::uint32_t>(adler));
  appendChunk(png, "IDAT", z);
  appendChunk(png, "IEND", "");
  return png;
}

}  // namespace ssl
