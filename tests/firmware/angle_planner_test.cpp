#include "ssl_fw/angle_planner.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "ssl_fw/yaw_correction.hpp"

namespace ssl_fw {
namespace {

struct Run {
  float yaw_rad;
  float time_to_target_s;  // first time |e| < tolerance and the rate is ~0; −1 if never
  float max_abs_rate_rad_s;
  float max_rate_step_rad_s;
  float min_yaw_rad;  // along the unwrapped path, to see which way it went
  float max_yaw_rad;
};

// Runs the planner as the robot does: the command of one period is the rate over that period
// (an ideal actuator), and the planner's "current rate" is its own previous command.
Run simulate(float yaw0_rad, float target_rad, const AnglePlannerLimits& limits, float dt_s, float t_end_s) {
  Run r{yaw0_rad, -1.0f, 0.0f, 0.0f, yaw0_rad, yaw0_rad};
  float unwrapped = yaw0_rad;
  float rate = 0.0f;
  const int steps = static_cast<int>(t_end_s / dt_s);
  for (int k = 0; k < steps; ++k) {
    const YawRateCommand c = planYawRate(wrapAngle(unwrapped), rate, target_rad, limits, dt_s);
    REQUIRE(c.status == AnglePlannerStatus::kOk);
    r.max_abs_rate_rad_s = std::fmax(r.max_abs_rate_rad_s, std::fabs(c.yaw_rate_cmd_rad_s));
    r.max_rate_step_rad_s = std::fmax(r.max_rate_step_rad_s, std::fabs(c.yaw_rate_cmd_rad_s - rate));
    rate = c.yaw_rate_cmd_rad_s;
    unwrapped += rate * dt_s;
    r.min_yaw_rad = std::fmin(r.min_yaw_rad, unwrapped);
    r.max_yaw_rad = std::fmax(r.max_yaw_rad, unwrapped);
    const float e = std::fabs(wrapAngle(target_rad - unwrapped));
    if (r.time_to_target_s < 0.0f && e < 1e-3f && std::fabs(rate) < 0.05f) {
      r.time_to_target_s = static_cast<float>(k + 1) * dt_s;
    }
  }
  r.yaw_rad = wrapAngle(unwrapped);
  return r;
}

}  // namespace

TEST_CASE("angle planner respects omega_max and alpha_max and reaches a far target in trapezoid time",
          "[firmware][planner]") {
  const AnglePlannerLimits limits{2.0f, 10.0f};
  const float dt = 0.001f;
  const Run r = simulate(0.0f, 3.0f, limits, dt, 3.0f);
  CHECK(r.max_abs_rate_rad_s <= 2.0f + 1e-6f);
  CHECK(r.max_rate_step_rad_s <= 10.0f * dt * 1.0001f);
  CHECK(r.yaw_rad == Approx(3.0f).margin(1e-3));
  // Time-optimal from rest to rest with a cruise phase: |e|/ω_max + ω_max/α_max = 1.5 + 0.2 = 1.7 s.
  REQUIRE(r.time_to_target_s > 0.0f);
  // The tolerance (1e-3 rad, 0.05 rad/s) is met up to 0.05/α_max = 5 ms before the exact stop.
  CHECK(r.time_to_target_s >= 1.7f - 0.01f);
  CHECK(r.time_to_target_s <= 1.7f + 0.03f);
  // No overshoot beyond the tolerance: the discrete braking curve stops on the target.
  CHECK(r.max_yaw_rad <= 3.0f + 1e-3f);
}

TEST_CASE("angle planner reaches a near target in triangle time", "[firmware][planner]") {
  const AnglePlannerLimits limits{4.0f, 10.0f};
  const float dt = 0.001f;
  const Run r = simulate(0.2f, 1.2f, limits, dt, 2.0f);
  CHECK(r.max_abs_rate_rad_s <= 4.0f + 1e-6f);
  CHECK(r.max_rate_step_rad_s <= 10.0f * dt * 1.0001f);
  CHECK(r.yaw_rad == Approx(1.2f).margin(1e-3));
  // ω_max²/α_max = 1.6 rad > 1 rad: no cruise; t = 2·sqrt(|e|/α_max) = 2·sqrt(0.1) = 0.6325 s.
  REQUIRE(r.time_to_target_s > 0.0f);
  CHECK(r.time_to_target_s >= 0.6325f - 0.01f);  // as above: 5 ms of final braking inside the band
  CHECK(r.time_to_target_s <= 0.6325f + 0.03f);
  CHECK(r.max_yaw_rad <= 1.2f + 1e-3f);
}

TEST_CASE("angle planner takes the short way across plus or minus pi", "[firmware][planner]") {
  const AnglePlannerLimits limits{3.0f, 20.0f};
  const float dt = 0.001f;
  // From −3.0 to 3.0 rad: the short way is −0.2832 rad (through −π), not +6 rad.
  const Run r = simulate(-3.0f, 3.0f, limits, dt, 1.0f);
  CHECK(r.yaw_rad == Approx(3.0f).margin(1e-3));
  CHECK(r.max_yaw_rad <= -3.0f + 1e-6f);                                 // never turned the long way
  CHECK(r.min_yaw_rad == Approx(-3.0f - (2.0f * kPiF - 6.0f)).margin(2e-3));  // went down by 0.2832
  // Triangle: 2·sqrt(0.2832/20) = 0.238 s.
  REQUIRE(r.time_to_target_s > 0.0f);
  CHECK(r.time_to_target_s <= 0.238f + 0.03f);
  // And the other way, from 3.0 to −3.0: up through +π.
  const Run back = simulate(3.0f, -3.0f, limits, dt, 1.0f);
  CHECK(back.yaw_rad == Approx(-3.0f).margin(1e-3));
  CHECK(back.min_yaw_rad >= 3.0f - 1e-6f);
}

TEST_CASE("angle planner holds at the target and brakes a spinning robot within alpha_max", "[firmware][planner]") {
  const AnglePlannerLimits limits{4.0f, 10.0f};
  const YawRateCommand hold = planYawRate(0.5f, 0.0f, 0.5f, limits, 0.001f);
  CHECK(hold.status == AnglePlannerStatus::kOk);
  CHECK(hold.yaw_rate_cmd_rad_s == 0.0f);
  // Spinning at +4 rad/s away from a target behind: the command can only fall by α_max·dt = 0.01.
  const YawRateCommand brake = planYawRate(0.0f, 4.0f, -1.0f, limits, 0.001f);
  CHECK(brake.yaw_rate_cmd_rad_s == Approx(3.99f).margin(1e-5));
  // A measured rate above ω_max is brought back to ω_max at once.
  const YawRateCommand over = planYawRate(0.0f, 6.0f, 2.0f, limits, 0.001f);
  CHECK(over.yaw_rate_cmd_rad_s == 4.0f);
}

TEST_CASE("angle planner reports bad input with a zero command", "[firmware][planner]") {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  CHECK(planYawRate(0.0f, 0.0f, 1.0f, {0.0f, 10.0f}, 0.001f).status == AnglePlannerStatus::kBadLimits);
  CHECK(planYawRate(0.0f, 0.0f, 1.0f, {4.0f, nan}, 0.001f).status == AnglePlannerStatus::kBadLimits);
  CHECK(planYawRate(0.0f, 0.0f, 1.0f, {4.0f, 10.0f}, 0.0f).status == AnglePlannerStatus::kBadPeriod);
  const YawRateCommand bad = planYawRate(nan, 0.0f, 1.0f, {4.0f, 10.0f}, 0.001f);
  CHECK(bad.status == AnglePlannerStatus::kBadState);
  CHECK(bad.yaw_rate_cmd_rad_s == 0.0f);
}

}  // namespace ssl_fw
