// IMU yaw correction on the robot: the paper's eq. (3), in single precision, without a heap.
//
// Δθ = θ_c^IMU − θ_c^SSL is sent by the software layer (the IMU's offset from the vision frame);
// a target yaw from the software, in the vision (SSL) frame, becomes θ_t^IMU = θ_t^SSL + Δθ, which
// the robot's angular-velocity planner tracks against its own IMU. All angles in rad, wrapped to
// (−π, π]. Freestanding: no exceptions, no allocation.
#pragma once

namespace ssl_fw {

inline constexpr float kPiF = 3.14159265358979f;

/// `angle_rad` wrapped to (−π, π]. Non-finite input gives 0 (the firmware never traps on data).
float wrapAngle(float angle_rad);

/// θ_t^IMU = wrap(θ_t^SSL + Δθ): a vision-frame target yaw in the IMU frame.
float targetYawInImuFrame(float target_yaw_ssl_rad, float offset_imu_minus_ssl_rad);

/// θ^SSL = wrap(θ^IMU − Δθ): the IMU's yaw in the vision frame.
float imuYawInVisionFrame(float yaw_imu_rad, float offset_imu_minus_ssl_rad);

}  // namespace ssl_fw
