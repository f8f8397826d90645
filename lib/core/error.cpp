#include "ssltool/core/error.hpp"

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

namespace ssl {
namespace {

// The length of the valid UTF-8 sequence at the start of `s` (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0 when it does not start with one.
std::size_t utf8Length(std::string_view s) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char b0 = byte(0);
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the range of the second byte
  if (b0 < 0x80) return 1;
  if (b0 >= 0xc2 && b0 <= 0xdf) {
    n = 2;
  } else if (b0 >= 0xe0 && b0 <= 0xef) {
    n = 3;
    if (b0 == 0xe0) lo = 0xa0;  // overlong
    if (b0 == 0xed) hi = 0x9f;  // surrogates
  } else if (b0 >= 0xf0 && b0 <= 0xf4) {
    n = 4;
    if (b0 == 0xf0) lo = 0x90;  // overlong
    if (b0 == 0xf4) hi = 0x8f;  // above U+10FFFF
  } else {
    return 0;
  }
  if (s.size() < n || byte(1) < lo || byte(1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i) {
    if (byte(i) < 0x80 || byte(i) > 0xbf) return 0;
  }
  return n;
}

// Appends the escaped text of `value` to `out`, at most `max_chars` characters; returns whether all of it fit.
bool appendShown(std::string& out, std::string_view value, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < value.size();) {
    const auto b = static_cast<unsigned char>(value[i]);
    const std::size_t n = utf8Length(value.substr(i));
    const bool escape = n == 0 || b < 0x20 || b == 0x7f;
    const std::size_t width = escape ? 4 : 1;
    if (chars + width > max_chars) return false;
    if (escape) {
      out += fmt::format("\\x{:02x}", b);
      i += 1;
    } else {
      out.append(value.substr(i, n));
      i += n;
    }
    chars += width;
  }
  return true;
}

constexpr std::string_view kCutMarker = "…";

std::string cutMarker(std::size_t bytes) { return fmt::format("{}({} bytes)", kCutMarker, bytes); }

}  // namespace

std::string shownJsonError(std::string_view what) {
  for (std::string_view marker : {std::string_view("last read: '"), std::string_view("parsing '")}) {
    const std::size_t at = what.find(marker);
    if (at == std::string_view::npos || what.back() != '\'' || at + marker.size() >= what.size()) continue;
    const std::size_t start = at + marker.size() - 1;  // the opening quote
    const std::string_view token = what.substr(start + 1, what.size() - start - 2);
    return shownValue(what.substr(0, start), 3 * kShownValueChars) + quotedValue(token);
  }
  return shownValue(what, 3 * kShownValueChars);
}

std::string shownValue(std::string_view value, std::size_t max_chars) {
  std::string out;
  if (!appendShown(out, value, max_chars)) out += cutMarker(value.size());
  return out;
}

std::string quotedValue(std::string_view value) {
  std::string out = "'";
  const bool whole = appendShown(out, value, kShownValueChars);
  out += '\'';
  if (!whole) out += cutMarker(value.size());
  return out;
}

}  // namespace ssl

namespace ssl::detail {

void demandFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "ssltool: internal error: SSL_DEMAND(%s) failed at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace ssl::detail
