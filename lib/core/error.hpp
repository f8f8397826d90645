// Errors of the ssl library: what is the caller's fault, and what is ours.
//
// InputError is for anything that comes from a user or a file (a bad option value, a broken
// parameter file, a corrupt log): the CLI turns it into exit code 2 and one line on stderr.
// Any other exception is a failure while running (exit 1). Programmer errors (a broken
// precondition inside the library) go to SSL_DEMAND, which is always armed and aborts: never use
// it on input.
#pragma once

#include <stdexcept>
#include <string>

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
