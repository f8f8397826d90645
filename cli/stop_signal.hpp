// Ctrl-C as "stop" for the commands that run until told (log record, sim --serve): while a
// StopOnSignal lives, SIGINT and SIGTERM set its flag (the loop polls it and ends cleanly, exit 0)
// instead of main's handler (remove the temporaries, die); the handlers before it come back after.
#pragma once

#include <atomic>
#include <csignal>

namespace ssl::cli {

class StopOnSignal {
 public:
  /// Clears the flag and installs the handlers. One at a time (the flag is the process's).
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// Set by the first SIGINT or SIGTERM.
  const std::atomic<bool>& flag() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace ssl::cli
