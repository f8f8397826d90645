#include "ssltool/core/error.hpp"

#include <cstdio>
#include <cstdlib>

namespace ssl::detail {

void demandFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "ssltool: internal error: SSL_DEMAND(%s) failed at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace ssl::detail
