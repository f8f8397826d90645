#include "ssl_fw/angle_planner.hpp"

#include "ssl_fw/yaw_correction.hpp"

namespace ssl_fw {
namespace {

bool finite(float v) { return v == v && v <= 3.0e38f && v >= -3.0e38f; }

bool positive(float v) { return finite(v) && v > 0.0f; }

// Square root by Newton's method (freestanding: no <cmath> needed); x ≥ 0.
float sqrtNonNegative(float x) {
  if (!(x > 0.0f)) return 0.0f;
  float r = x > 1.0f ? x : 1.0f;  // start above the root: the iteration then falls monotonically
  for (int i = 0; i < 64; ++i) {
    const float next = 0.5f * (r + x / r);
    if (!(next < r)) break;
    r = next;
  }
  return r;
}

float minF(float a, float b) { return a < b ? a : b; }
float absF(float v) { return v < 0.0f ? -v : v; }

}  // namespace

YawRateCommand planYawRate(float yaw_rad, float yaw_rate_rad_s, float target_yaw_rad,
                           const AnglePlannerLimits& limits, float dt_s) {
  if (!positive(limits.omega_max_rad_s) || !positive(limits.alpha_max_rad_s2)) {
    return {0.0f, AnglePlannerStatus::kBadLimits};
  }
  if (!positive(dt_s)) return {0.0f, AnglePlannerStatus::kBadPeriod};
  if (!finite(yaw_rad) || !finite(yaw_rate_rad_s) || !finite(target_yaw_rad)) {
    return {0.0f, AnglePlannerStatus::kBadState};
  }
  const float e_rad = wrapAngle(target_yaw_rad - yaw_rad);
  const float dist_rad = absF(e_rad);
  const float alpha = limits.alpha_max_rad_s2;
  // Braking one period at a time from v covers v²/(2α) + v·dt/2: the largest v that still stops
  // within dist solves v² + α·dt·v − 2·α·dist = 0.
  const float half_step = 0.5f * alpha * dt_s;
  const float brake_rad_s = sqrtNonNegative(half_step * half_step + 2.0f * alpha * dist_rad) - half_step;
  float speed_rad_s = minF(limits.omega_max_rad_s, minF(brake_rad_s, dist_rad / dt_s));
  const float wanted_rad_s = e_rad < 0.0f ? -speed_rad_s : speed_rad_s;
  // Rate limit: at most α_max·dt away from the current rate; and never beyond ±ω_max, even when
  // the current rate already is (a measured rate above the limit is brought back at once).
  const float step_rad_s = alpha * dt_s;
  float cmd = wanted_rad_s;
  if (cmd > yaw_rate_rad_s + step_rad_s) cmd = yaw_rate_rad_s + step_rad_s;
  if (cmd < yaw_rate_rad_s - step_rad_s) cmd = yaw_rate_rad_s - step_rad_s;
  if (cmd > limits.omega_max_rad_s) cmd = limits.omega_max_rad_s;
  if (cmd < -limits.omega_max_rad_s) cmd = -limits.omega_max_rad_s;
  return {cmd, AnglePlannerStatus::kOk};
}

}  // namespace ssl_fw
