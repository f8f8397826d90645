// Runs the built ssltool binary in a shell and captures its exit code, stdout and stderr, and the
// most memory it held. BackgroundSsltool starts one without a shell and lets the test signal it
// while it runs.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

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

/// `ssltool <args>` running in the background (posix_spawn, each string one argument), stdin from
/// /dev/null, stdout and stderr into files of its own, every signal at its default action and none
/// blocked, whatever the test's own are (a shell's background job would ignore SIGINT).
class BackgroundSsltool {
 public:
  /// @throws std::system_error when it cannot be started.
  explicit BackgroundSsltool(const std::vector<std::string>& args);
  /// Kills (SIGKILL) and reaps it when it still runs.
  ~BackgroundSsltool();
  BackgroundSsltool(const BackgroundSsltool&) = delete;
  BackgroundSsltool& operator=(const BackgroundSsltool&) = delete;

  /// Sends it `signal_number`.
  void signal(int signal_number) const;
  /// Waits for it to end, `timeout` at most: its exit code, or 128 + N when signal N ended it, as a
  /// shell reports it; -1 when it still ran, and was then killed.
  int wait(std::chrono::milliseconds timeout);
  /// What it printed on stderr so far.
  std::string err() const;
  /// What it printed on stdout so far.
  std::string out() const;

 private:
  TempDir dir_{"background"};
  pid_t pid_ = -1;
  bool reaped_ = false;
};

}  // namespace ssl::test
