#include "ssltool/pipeline/capture_time_check.hpp"

#include <cmath>

namespace ssl {

bool CaptureTimeCheck::plausible(double t_capture) {
  if (!std::isfinite(t_capture) || t_capture < 0) return false;
  const bool on_clock = !clock_ || std::abs(t_capture - *clock_) <= kMaxCaptureJump_s;
  const bool new_clock = held_ && t_capture > *held_ && t_capture - *held_ <= kMaxCaptureJump_s;
  if (!on_clock && !new_clock) {
    held_ = t_capture;
    return false;
  }
  clock_ = t_capture;
  held_.reset();
  return true;
}

}  // namespace ssl
