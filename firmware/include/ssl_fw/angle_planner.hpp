// Angular-velocity planning on the robot: a time-optimal (bang-bang, trapezoidal) yaw-rate profile
// toward a target yaw, run once per control period (1 kHz on the robot, against the IMU yaw).
//
// Each period: e = wrapAngle(target − yaw) (the short way round, across ±π); the wanted rate is
// sign(e)·min(ω_max, ω_brake(|e|), |e|/dt), where ω_brake is the largest rate from which braking
// at α_max, one period at a time, still stops within |e| (the discrete form of sqrt(2·α_max·|e|):
// v²/(2α) + v·dt/2 = |e|); the command moves from the current rate toward it by at most α_max·dt.
// The |e|/dt bound makes the last step land on the target instead of overshooting it. All angles
// in rad, wrapped to (−π, π]; rates in rad/s; dt in s. Freestanding: float, no heap, no exceptions.
#pragma once

namespace ssl_fw {

/// The limits of the yaw-rate profile.
struct AnglePlannerLimits {
  float omega_max_rad_s;   ///< |ω_cmd| ≤ this (rad/s), > 0
  float alpha_max_rad_s2;  ///< |ω_cmd − ω_now| ≤ this·dt (rad/s²), > 0
};

enum class AnglePlannerStatus : unsigned char {
  kOk,          ///< the command is planned
  kBadLimits,   ///< ω_max or α_max not finite and positive: the command is 0
  kBadPeriod,   ///< dt not finite and positive: the command is 0
  kBadState,    ///< yaw, yaw rate or target not finite: the command is 0
};

struct YawRateCommand {
  float yaw_rate_cmd_rad_s;  ///< the yaw rate to command for the next period (rad/s)
  AnglePlannerStatus status;
};

/// The yaw rate to command for the next `dt_s`.
/// @param yaw_rad          current yaw (rad), in the same frame as `target_yaw_rad`
/// @param yaw_rate_rad_s   the rate the profile is at now: the previous command (the planner's own
///                         reference) or a measured rate (rad/s)
/// @param target_yaw_rad   wanted yaw (rad)
/// Any invalid input gives a 0 command with a status other than kOk (the firmware never traps).
YawRateCommand planYawRate(float yaw_rad, float yaw_rate_rad_s, float target_yaw_rad,
                           const AnglePlannerLimits& limits, float dt_s);

}  // namespace ssl_fw
