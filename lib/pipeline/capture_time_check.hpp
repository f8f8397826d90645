// Which capture times a frame source hands on to the tracker (pipeline/log_world.hpp): a frame whose
// t_capture is not plausible is skipped and counted, so that it neither moves the tracker's clock
// nor breaks the strictly increasing times of the states made from it.
//
// Plausible: finite, ≥ 0, and within kMaxCaptureJump_s (a day) of the previous plausible frame's
// time, either way. ssl-vision's clock is the camera computer's (Unix time), a simulator's counts
// from its start; both run at about a second a second, so consecutive frames lie milliseconds apart,
// and a clock reset within a day (vision or the simulator restarted) stays plausible: the tracker
// starts over (world/tracker.hpp). A frame more than a day away is skipped and held as the possible
// start of a new clock, which the next frame confirms when it is later than the held one and within
// a day of it (a clock that runs: a log of two sessions, a simulator followed by ssl-vision); the
// confirming frame is plausible, the held one stays skipped. So a single wild time (1e308, a flipped
// bit) costs its own frame only. Times in seconds, the cameras' t_capture clock.
// Not handled: a wild time in the very first frame, which has no clock to be compared with: it
// starts the clock, and the frames after it start a new one (a clock reset of the tracker).
#pragma once

#include <optional>

namespace ssl {

/// The largest jump between the capture times of consecutive frames that is not a new clock [s].
inline constexpr double kMaxCaptureJump_s = 86400;

class CaptureTimeCheck {
 public:
  /// Whether the frame at `t_capture` [s], the next in arrival order, is plausible (see the top);
  /// remembers it as the clock's time when it is, as a possible new clock when it jumps.
  bool plausible(double t_capture);

  /// The time of the latest plausible frame; none before the first.
  std::optional<double> clock() const { return clock_; }

 private:
  std::optional<double> clock_;
  std::optional<double> held_;  // the latest frame that jumped: a new clock, if the next one runs on from it
};

}  // namespace ssl
