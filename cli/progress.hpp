// One progress line on stderr, redrawn in place ('\r'), only when stderr is a terminal: piped or
// redirected, a subcommand's stderr holds its messages and nothing else. Used by heatmap (percent
// of a map), log record (packets so far) and log export (states so far).
#pragma once

#include <chrono>
#include <string_view>

namespace ssl::cli {

class ProgressLine {
 public:
  /// How finish() leaves the terminal.
  enum class Finish {
    kNewlineIfDrawn,  ///< a newline after the line, when anything was drawn (log export)
    kNewline,         ///< a newline on a terminal, drawn or not: Ctrl-C's echo ends the line (log record)
    kErase,           ///< the line blanked (72 columns) and the cursor back at its start, when drawn (heatmap)
  };
  /// How often it is drawn: nothing until `delay` after construction, then at most once an
  /// `interval` (zero: every draw() draws).
  struct Pace {
    std::chrono::milliseconds delay{0};
    std::chrono::milliseconds interval{0};
  };

  /// Drawn at every draw().
  explicit ProgressLine(Finish finish);
  ProgressLine(Finish finish, Pace pace);

  /// Whether stderr is a terminal; when not, draw() and finish() write nothing.
  bool enabled() const { return enabled_; }
  /// Whether draw() would draw now (enabled, and the pace allows it): callers can skip formatting.
  bool due() const;
  /// Replaces the line by `text` ("\r" + text, flushed) when due().
  void draw(std::string_view text);
  /// Ends the line as `Finish` says. Call it once, before writing anything else to stderr.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  Finish finish_;
  Pace pace_;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

}  // namespace ssl::cli
