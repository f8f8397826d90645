#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace ssl::cli {
namespace {
constexpr int kEraseColumns = 72;
}  // namespace

ProgressLine::ProgressLine(Finish finish) : ProgressLine(finish, Pace{}) {}

ProgressLine::ProgressLine(Finish finish, Pace pace)
    : finish_(finish), pace_(pace), enabled_(::isatty(STDERR_FILENO) != 0) {}

bool ProgressLine::due() const {
  if (!enabled_) return false;
  if (pace_.delay.count() == 0 && pace_.interval.count() == 0) return true;
  const Clock::time_point now = Clock::now();
  return now - start_ >= pace_.delay && now - last_ >= pace_.interval;
}

void ProgressLine::draw(std::string_view text) {
  if (!due()) return;
  last_ = Clock::now();
  drawn_ = true;
  std::string line = "\r";
  line += text;
  std::fwrite(line.data(), 1, line.size(), stderr);
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (!enabled_) return;
  switch (finish_) {
    case Finish::kNewlineIfDrawn:
      if (drawn_) std::fputc('\n', stderr);
      break;
    case Finish::kNewline:
      std::fputc('\n', stderr);
      break;
    case Finish::kErase:
      if (drawn_) std::fprintf(stderr, "\r%*s\r", kEraseColumns, "");
      break;
  }
}

}  // namespace ssl::cli
