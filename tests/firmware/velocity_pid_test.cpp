#include "ssl_fw/velocity_pid.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

namespace ssl_fw {
namespace {

struct StepResponse {
  float final_v;
  float settle_time_s;  // last time |v − setpoint| exceeded the band, + dt
  float max_abs_u;
  float max_abs_integrator;
};

// A first-order plant v' = (g·u − v)/τ (g: its DC gain) driven by the PID at dt toward `setpoint`.
StepResponse stepResponse(VelocityPid pid, float setpoint, float plant_gain, float tau_s, float dt_s, float t_end_s,
                          float band) {
  StepResponse r{0.0f, 0.0f, 0.0f, 0.0f};
  float v = 0.0f;
  const int steps = static_cast<int>(t_end_s / dt_s);
  for (int k = 0; k < steps; ++k) {
    const float u = pid.step(setpoint, v, dt_s);
    r.max_abs_u = std::fmax(r.max_abs_u, std::fabs(u));
    r.max_abs_integrator = std::fmax(r.max_abs_integrator, std::fabs(pid.integrator));
    v += (plant_gain * u - v) * dt_s / tau_s;
    if (std::fabs(v - setpoint) > band) r.settle_time_s = static_cast<float>(k + 1) * dt_s;
  }
  r.final_v = v;
  return r;
}

}  // namespace

TEST_CASE("velocity PID with I tracks a step on a first-order plant without steady error", "[firmware][pid]") {
  // Plant gain 0.8 (the wheels lose 20 %), τ = 50 ms; a P-only loop would stop at
  // g·kp/(1 + g·kp) = 0.8·2/2.6 = 61.5 % of the step. With I it must reach the setpoint.
  const VelocityPid pid{{2.0f, 40.0f, 0.0f}, 5.0f, 5.0f};
  const StepResponse r = stepResponse(pid, 1.0f, 0.8f, 0.05f, 0.001f, 2.0f, 0.02f);
  CHECK(r.final_v == Approx(1.0f).margin(1e-3));
  CHECK(r.settle_time_s < 0.5f);
  CHECK(r.max_abs_u <= 5.0f);
}

TEST_CASE("velocity PID without I keeps the proportional steady error", "[firmware][pid]") {
  const VelocityPid pid{{2.0f, 0.0f, 0.0f}, 5.0f, 5.0f};
  const StepResponse r = stepResponse(pid, 1.0f, 0.8f, 0.05f, 0.001f, 2.0f, 0.02f);
  // Steady state of v = g·kp·(1 − v): v = 1.6/2.6 = 0.61538.
  CHECK(r.final_v == Approx(1.6f / 2.6f).margin(1e-3));
}

TEST_CASE("velocity PID clamps its output and its integrator", "[firmware][pid]") {
  // A setpoint the plant cannot reach with |u| ≤ 1: v → g·1 = 0.8 < 2; the output sits at the
  // clamp, and the integrator neither exceeds its limit nor winds up past it.
  const VelocityPid pid{{1.0f, 50.0f, 0.0f}, 0.5f, 1.0f};
  const StepResponse r = stepResponse(pid, 2.0f, 0.8f, 0.05f, 0.001f, 1.0f, 0.02f);
  CHECK(r.max_abs_u <= 1.0f);
  CHECK(r.max_abs_integrator <= 0.5f);
  CHECK(r.final_v == Approx(0.8f).margin(1e-3));
  // Anti-windup: once the setpoint drops back into reach the loop recovers quickly.
  VelocityPid recovering{{1.0f, 50.0f, 0.0f}, 0.5f, 1.0f};
  float v = 0.0f;
  for (int k = 0; k < 1000; ++k) v += (0.8f * recovering.step(2.0f, v, 0.001f) - v) * 0.001f / 0.05f;
  for (int k = 0; k < 1000; ++k) v += (0.8f * recovering.step(0.4f, v, 0.001f) - v) * 0.001f / 0.05f;
  CHECK(v == Approx(0.4f).margin(1e-3));
}

TEST_CASE("velocity PID ignores non-finite input and reset clears the state", "[firmware][pid]") {
  VelocityPid pid{{2.0f, 10.0f, 0.01f}, 1.0f, 3.0f};
  const float u = pid.step(1.0f, 0.0f, 0.001f);
  CHECK(u == Approx(2.0f + 10.0f * 0.001f).margin(1e-6));  // kp·e + ki·e·dt, no derivative on step one
  CHECK(pid.step(std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.001f) == u);
  CHECK(pid.step(1.0f, 0.0f, 0.0f) == u);
  pid.reset();
  CHECK(pid.integrator == 0.0f);
  CHECK_FALSE(pid.has_last);
  CHECK(pid.step(0.0f, 0.0f, 0.001f) == 0.0f);
}

}  // namespace ssl_fw
