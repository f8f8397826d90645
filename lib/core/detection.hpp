// What one camera saw in one frame: the tracker's input (world/tracker.hpp), in SI units and the
// field frame F (core/vec2.hpp), already converted from ssl-vision's millimetres by io/.
//
// Times are in the camera computer's clock (ssl-vision's t_capture and t_sent, or a simulator's own
// clock); the tracker outputs states in the time base of t_capture. Plain data: no invariants are
// enforced here; validateFrame() (world/tracker.hpp) checks a frame before the tracker takes it.
// Not carried: pixel coordinates, robot heights, the ball's area.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"

namespace ssl {

/// One ball candidate of one camera frame.
struct BallDetection {
  Vec2 pos = Vec2::Zero();  ///< p_FB, the ball's centre projected on the floor [m]
  double z = 0;             ///< height above the floor [m]; 0 when the camera does not estimate it
  double confidence = 1;    ///< the camera's confidence, in [0, 1]
};

/// One robot of one camera frame, identified by its pattern (team colour and id).
struct RobotDetection {
  TeamColor team = TeamColor::kYellow;
  int id = 0;                         ///< robot id within its team, 0..kMaxRobotId (core/world_state.hpp)
  Vec2 pos = Vec2::Zero();            ///< p_FR, the robot's centre [m]
  std::optional<double> orientation;  ///< theta_FR [rad]; none when the pattern gave no heading
  double confidence = 1;              ///< in [0, 1]
};

/// One frame of one camera.
struct CameraFrame {
  int camera_id = 0;               ///< 0..kMaxCameraId
  std::uint32_t frame_number = 0;  ///< the camera's frame counter
  double t_capture = 0;            ///< when the image was taken [s, camera computer's clock]
  double t_sent = 0;               ///< when the packet left the camera computer [s, same clock]
  std::vector<BallDetection> balls;
  std::vector<RobotDetection> robots;
};

/// The largest camera id a frame may carry (ssl-vision numbers its cameras from 0; 8 are usual).
inline constexpr int kMaxCameraId = 31;

/// A frame as a receiver got it: what a log stores and a live socket delivers, in arrival order.
struct ReceivedFrame {
  double t_receive = 0;  ///< when it arrived [s, the receiver's clock]
  CameraFrame frame;
};

}  // namespace ssl
