// The tracker's parameters (world/tracker.hpp): Kalman noises, association gates, kick detection
// and timeouts, SI units.
//
// The tracker section of the parameters (core/param_section.hpp): the keys of TrackerParams with
// their units, rules and docs (tracker_params.cpp), and its defaults, data/params/tracker.json,
// compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The tracker (world/tracker.hpp): Kalman filters of the ball and the robots, association gates,
/// kick detection and timeouts. Noise figures are standard deviations; "process noise" is the
/// spectral density q = noise² of the white acceleration the motion model does not explain.
struct TrackerParams {
  double max_frame_lag = 0;          ///< frames older than the newest capture by more are stale [s], > 0
  double clock_reset = 0;            ///< a frame this much older than the newest means a clock reset [s], > 0
  double min_confidence = 0;         ///< detections below are ignored [−], in [0, 1]
  double ball_pos_noise = 0;         ///< ball measurement noise [m], > 0
  double ball_accel_noise = 0;       ///< ball process noise [m/s^1.5], > 0
  double ball_init_vel_noise = 0;    ///< prior velocity noise of a new or reset ball track [m/s], > 0
  double ball_gate = 0;              ///< ball association gate right after an update [m], > 0
  double ball_gate_speed = 0;        ///< growth of the ball gate with the time unseen [m/s], ≥ 0
  double ball_gate_max = 0;          ///< largest ball gate [m], > 0
  double ball_kick_nis = 0;          ///< normalized innovation² beyond which a kick is suspected [−], > 0
  double ball_confirm_updates = 0;   ///< updates before a ball track may be the ball [−], ≥ 0 (integer part)
  double ball_stale_time = 0;        ///< a ball track unseen longer loses to a fresher one [s], > 0
  double ball_timeout = 0;           ///< a ball track unseen longer is dropped [s], > 0
  double robot_pos_noise = 0;        ///< robot position measurement noise [m], > 0
  double robot_angle_noise = 0;      ///< robot orientation measurement noise [rad], > 0
  double robot_accel_noise = 0;      ///< robot translation process noise [m/s^1.5], > 0
  double robot_angular_accel_noise = 0;  ///< robot rotation process noise [rad/s^1.5], > 0
  double robot_init_vel_noise = 0;   ///< prior velocity noise of a new robot track [m/s], > 0
  double robot_init_angvel_noise = 0;///< prior angular velocity noise of a new robot track [rad/s], > 0
  double robot_gate = 0;             ///< robot association gate right after an update [m], > 0
  double robot_gate_accel = 0;       ///< the robot gate grows by robot_gate_accel·Δt²/2 unseen [m/s²], ≥ 0
  double robot_confirm_updates = 0;  ///< updates before a robot is reported [−], ≥ 0 (integer part)
  double robot_timeout = 0;          ///< a robot unseen longer is dropped [s], > 0
};

/// The tracker section: the keys and the defaults of TrackerParams.
const ParamSection<TrackerParams>& trackerParamsSection();

}  // namespace ssl
