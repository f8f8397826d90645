// Runs the built ssltool binary in a shell and captures its exit code, stdout and stderr, and the
// most memory it held.
#pragma once

#include <string>

namespace ssl::test {

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  /// The largest resident set of the shell and what it ran (wait4's ru_maxrss) [KiB]. The shell is
  /// forked from the test, so it counts the test's own resident memory at that moment too: a test
  /// that checks it keeps its own memory small.
  long peak_rss_kb = 0;
};

/// Runs `ssltool <args>` (args are passed to /bin/sh as written) with stdin from /dev/null.
RunResult runSsltool(const std::string& args);

}  // namespace ssl::test
