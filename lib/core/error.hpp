// Errors of the ssl library: what is the caller's fault, and what is ours.
//
// InputError is for anything that comes from a user or a file (a bad option value, a broken
// parameter file, a corrupt log): the CLI turns it into exit code 2 and one line on stderr.
// Any other exception is a failure while running (exit 1). Programmer errors (a broken
// precondition inside the library) go to SSL_DEMAND, which is always armed and aborts: never use
// it on input.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ssl {

/// A user or file input that the library refuses. The message names the option, file or key, the
/// offending value and the broken rule, e.g. `--params p.json: robot.v_max: expected a positive
/// number, got "fast"`.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Thrown by an entry point whose issue has not landed yet. The CLI reports it and exits 1.
class NotLandedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most characters of one value that a message shows (shownValue, quotedValue).
inline constexpr std::size_t kShownValueChars = 80;

/// How a message shows a value that came from input (an option's text, a JSON value, a CSV field),
/// so that a message stays one short line whatever the input holds: control bytes (0x00-0x1f,
/// 0x7f) and bytes that are not part of valid UTF-8 are written as \xNN (so escaping twice changes
/// nothing more), and past `max_chars` characters (an escape counts as its 4) the text is cut and
/// followed by "…" and the value's full size: `AAAA…(10485760 bytes)`. A value that is short and
/// clean comes back as it is.
std::string shownValue(std::string_view value, std::size_t max_chars = kShownValueChars);

/// shownValue between single quotes, the marker after the closing one: `'abc'`, `'AAAA'…(900 bytes)`.
std::string quotedValue(std::string_view value);

/// A JSON reader's message (nlohmann::json's what()) with the input it repeats at its end (`last
/// read: '…'`, `number overflow parsing '…'`) shown as quotedValue shows a value; any other text is
/// shownValue'd whole with room for the reader's own words (kShownValueChars * 3).
std::string shownJsonError(std::string_view what);

namespace detail {
[[noreturn]] void demandFailed(const char* condition, const char* file, int line);
}  // namespace detail

}  // namespace ssl

/// Always-armed assertion for programmer errors (Drake's DRAKE_DEMAND): prints and aborts. In CUDA
/// device code (SSL_HD functions run by a kernel) a failed demand traps instead: the kernel stops
/// and the host sees a launch failure (compute/cuda_heatmap.cu turns it into an exception).
#if defined(__CUDA_ARCH__)
#define SSL_DEMAND(condition) \
  do {                        \
    if (!(condition)) {       \
      __trap();               \
    }                         \
  } while (false)
#else
#define SSL_DEMAND(condition)                                        \
  do {                                                               \
    if (!(condition)) {                                              \
      ::ssl::detail::demandFailed(#condition, __FILE__, __LINE__);   \
    }                                                                \
  } while (false)
#endif
