#include "ssl_fw/yaw_correction.hpp"

namespace ssl_fw {
namespace {
// Beyond this magnitude a float no longer resolves a useful fraction of a turn (ulp ≈ 0.06 rad).
constexpr float kMaxMeaningfulAngle_rad = 1.0e6f;
}  // namespace

float wrapAngle(float angle_rad) {
  if (!(angle_rad == angle_rad) || angle_rad > kMaxMeaningfulAngle_rad || angle_rad < -kMaxMeaningfulAngle_rad) {
    return 0.0f;  // NaN, infinite or huge: no meaningful angle, and the firmware never traps on data
  }
  constexpr float kTwoPi = 2.0f * kPiF;
  const int turns = static_cast<int>(angle_rad / kTwoPi);  // |turns| ≤ 159155, no overflow
  angle_rad -= static_cast<float>(turns) * kTwoPi;          // now within (−2π, 2π)
  if (angle_rad > kPiF) angle_rad -= kTwoPi;
  if (angle_rad <= -kPiF) angle_rad += kTwoPi;
  return angle_rad;
}

float targetYawInImuFrame(float target_yaw_ssl_rad, float offset_imu_minus_ssl_rad) {
  return wrapAngle(target_yaw_ssl_rad + offset_imu_minus_ssl_rad);
}

float imuYawInVisionFrame(float yaw_imu_rad, float offset_imu_minus_ssl_rad) {
  return wrapAngle(yaw_imu_rad - offset_imu_minus_ssl_rad);
}

}  // namespace ssl_fw
