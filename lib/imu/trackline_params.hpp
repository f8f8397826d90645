// The parameters of the trackline experiment (imu/trackline_sim.hpp): the path, the vision and IMU
// rates, noises and latencies, the angle planner's limits and the robot's velocity PID, SI units.
//
// The trackline section of the parameters (core/param_section.hpp): the keys of TracklineParams
// with their units, rules and docs (trackline_params.cpp), and its defaults,
// data/params/trackline.json, compiled in.
#pragma once

#include "ssltool/core/param_section.hpp"

namespace ssl {

/// The trackline experiment of the paper's "IMU For v2023 Robot" (Fig. 5), simulated by
/// imu/trackline_sim.hpp: a robot drives from a start pose onto the line y = 0 and along +x, its
/// angle planned in software from vision (case A) or on the robot from the IMU (case B).
struct TracklineParams {
  double speed = 0;           ///< speed along the line (+x) [m/s], > 0
  double lateral_gain = 0;    ///< software's pull toward the line: v_y = −lateral_gain·y [1/s], > 0
  double start_x = 0;         ///< start position x [m], finite
  double start_y = 0;         ///< start position y (distance from the line) [m], finite
  double start_yaw = 0;       ///< start heading (target heading is 0) [rad], finite
  double duration = 0;        ///< simulated time [s], > 0
  double vision_rate = 0;     ///< vision frames (and software cycles) per second [Hz], > 0
  double vision_latency = 0;  ///< capture-to-robot latency of a vision-based command [s], ≥ 0
  double vision_noise = 0;    ///< standard deviation of the vision yaw [rad], ≥ 0
  double imu_rate = 0;        ///< IMU samples and robot control cycles per second [Hz], > 0
  double imu_noise = 0;       ///< standard deviation of the IMU yaw [rad], ≥ 0
  double imu_bias_drift = 0;  ///< IMU yaw drift not removed by the calibration [rad/s], finite
  double imu_offset = 0;      ///< Δθ = θ^IMU − θ^SSL at power-on, known from calibration [rad], finite
  double omega_max = 0;       ///< yaw-rate limit of the angle planner [rad/s], > 0
  double alpha_max = 0;       ///< yaw-acceleration limit of the angle planner [rad/s²], > 0
  double actuator_tau = 0;    ///< first-order lag of the drive (body velocity and yaw rate) [s], > 0
  double velocity_kp = 0;     ///< robot velocity PID proportional gain (case B) [−], ≥ 0
  double velocity_ki = 0;     ///< robot velocity PID integral gain (case B) [1/s], ≥ 0
  double seed = 0;            ///< noise seed (its integer part) [−], ≥ 0
};

/// The trackline section: the keys and the defaults of TracklineParams.
const ParamSection<TracklineParams>& tracklineParamsSection();

}  // namespace ssl
