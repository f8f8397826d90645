// The trackline experiment of the paper's "IMU For v2023 Robot" (Fig. 5), simulated: a robot
// drives from a start pose onto the straight line y = 0 and then along it (+x); the largest
// lateral offset once on the line measures how well its angle is controlled.
//
// Model (planar, holonomic): the robot takes a body-frame velocity command and a yaw-rate
// command; the drive follows each with a first-order lag τ (actuator_tau); the body velocity is
// rotated into the field by the TRUE yaw. The simulation steps at 1/imu_rate. The software layer
// runs once per vision frame (vision_rate); a frame captured at t reaches the software, and its
// command the robot, at t + vision_latency; vision gives the true position (no noise) and the
// true yaw plus Gaussian noise (vision_noise). The software plans a field-frame velocity
// v_F = (speed, clamp(−lateral_gain·y, ±speed)) from the frame and a target yaw of 0.
//
//  * Case A (vision): the software also plans the yaw rate, with the same trapezoidal planner as
//    the firmware (ssl_fw::planYawRate, period 1/vision_rate) on the delayed, noisy vision yaw,
//    and converts v_F into the robot frame with that same vision yaw. The robot holds both
//    commands until the next packet; its body velocity is the lagged command (no IMU loop).
//  * Case B (IMU): the software sends v_F and θ_t^IMU = ssl_fw::targetYawInImuFrame(0, Δθ) (the
//    paper's eq. (3), Δθ = imu_offset known from a calibration). Every 1/imu_rate the robot reads
//    its IMU (θ^IMU = θ + imu_offset + imu_bias_drift·t + N(0, imu_noise)), plans the yaw rate
//    with ssl_fw::planYawRate toward θ_t^IMU, converts v_F into its frame with
//    ssl_fw::imuYawInVisionFrame(θ^IMU, Δθ), and drives each body axis with an ssl_fw::VelocityPid
//    (velocity_kp, velocity_ki) fed back with the IMU-integrated linear velocity, and the yaw
//    rate with a third one (same gains, clamps 0.5·ω_max and 2·ω_max) fed back with the gyro. The
//    accelerometer integration is modelled as exact (its drift is what the paper's vision
//    correction removes; the uncorrected yaw drift is imu_bias_drift), the gyro as exact.
//
// Not modelled: wheel slip, position noise of vision, latency of the software's position feedback
// beyond vision_latency, a Δθ re-estimated online.
#pragma once

#include <vector>

#include "ssltool/imu/trackline_params.hpp"

namespace ssl {

/// One run: samples every 1/imu_rate from t = 0 to duration, field frame.
struct TracklineResult {
  std::vector<double> t;    ///< time (s)
  std::vector<double> x;    ///< true position x (m)
  std::vector<double> y;    ///< true position y, the offset from the line (m)
  std::vector<double> yaw;  ///< true yaw (rad), wrapped to (−π, π]
  /// The largest |y| (m) over the samples from the first one with |y| < 1 cm (the robot has reached
  /// the line) to the end; +infinity if the robot never reaches the line.
  double max_offset_m = 0;
};

struct TracklineComparison {
  TracklineResult vision;  ///< case A: angle planned in software from vision at vision_rate
  TracklineResult imu;     ///< case B: angle planned on the robot from the IMU at imu_rate
};

/// Both cases from the same start, deterministic for a given `params.seed`.
/// @pre params satisfies the trackline section's rules (validateParams checks them).
/// @throws InputError "trackline: KEY: ..." if a key breaks its rule or range, or the run would
///         exceed kMaxSimulationSteps (duration × imu_rate, or its vision frames).
TracklineComparison simulateTrackline(const TracklineParams& params);

}  // namespace ssl
