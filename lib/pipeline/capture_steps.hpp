// Detection frames into capture steps: the frames of all cameras with one capture time are one step
// of the tracker, and one step makes one world state (pipeline/log_world.hpp).
//
// ssl-vision stamps each camera's frames with that camera's own t_capture: a step is one frame, and
// its state is due as soon as the tracker has taken it. grSim stamps the cameras of one simulation
// step with one t_capture, and sends them one after another: a step is several frames. A step is
// complete, and its state due, once it has as many cameras as the step before it had, so neither
// source waits for a frame in steady state; a step that stays short of that (a camera lost a packet,
// the first step) is closed by the next frame of another capture time, before the tracker takes
// that frame. A frame of the step's time arriving after its state (a camera more than before)
// refines the tracks, and so the next state. Frames older than the step (another camera's late
// frame) are no step's: the tracker takes or drops them (world/tracker.hpp), and the next state
// shows them. Times in seconds, the cameras' t_capture clock; camera ids 0..kMaxCameraId.
#pragma once

#include <bitset>
#include <cstddef>

#include "ssltool/core/detection.hpp"

namespace ssl {

class CaptureSteps {
 public:
  /// Whether a frame captured at `t` closes the open step (a step whose state is not yet handed
  /// on), because it has another time: the open step's state is due before the tracker takes it.
  bool closedBy(double t) const { return open_ && t != time_; }

  /// Records that the tracker took a frame of `camera_id` at `t`, its newest capture time. A time
  /// other than the latest step's (later, or earlier after a clock reset) starts a new open step.
  /// Returns whether the open step is complete with it: its state is due now.
  /// @pre camera_id in 0..kMaxCameraId.
  bool add(int camera_id, double t);

  /// The open step's state was handed on: no state is due before a frame of another time.
  void close() { open_ = false; }

  bool open() const { return open_; }   ///< a step whose state is not yet handed on
  double time() const { return time_; } ///< the latest step's capture time [s] (0 before the first)

 private:
  double time_ = 0;
  bool started_ = false;  // a step was ever added
  bool open_ = false;
  std::bitset<kMaxCameraId + 1> cameras_;  // of the latest step
  std::size_t expected_ = 0;               // cameras of the step before it; 0: none yet
};

}  // namespace ssl
