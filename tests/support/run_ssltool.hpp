// Runs the built ssltool binary in a shell and captures its exit code, stdout and stderr.
#pragma once

#include <string>

namespace ssl::test {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `ssltool <args>` (args are passed to /bin/sh as written) with stdin from /dev/null.
RunResult runSsltool(const std::string& args);

}  // namespace ssl::test
