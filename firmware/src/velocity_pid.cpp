#include "ssl_fw/velocity_pid.hpp"

namespace ssl_fw {
namespace {

bool finite(float v) { return v == v && v <= 3.0e38f && v >= -3.0e38f; }

float clampF(float v, float limit) {
  if (v > limit) return limit;
  if (v < -limit) return -limit;
  return v;
}

}  // namespace

float VelocityPid::step(float setpoint, float measured, float dt_s) {
  if (!finite(setpoint) || !finite(measured) || !finite(dt_s) || !(dt_s > 0.0f)) return last_output;
  const float out_limit = output_limit > 0.0f ? output_limit : 0.0f;
  const float int_limit = integrator_limit > 0.0f ? integrator_limit : 0.0f;
  const float e = setpoint - measured;
  const float d = has_last ? -(measured - last_measured) / dt_s : 0.0f;
  const float without_i = gains.kp * e + gains.kd_s * d;
  // Anti-windup: grow the integrator only while the output it would give is not saturated in the
  // direction the error pushes.
  const float grown = clampF(integrator + gains.ki_per_s * e * dt_s, int_limit);
  const float trial = without_i + grown;
  const bool saturating = (trial > out_limit && e > 0.0f) || (trial < -out_limit && e < 0.0f);
  // (the step ki·e·dt has the sign of e, so while saturating it could only wind further in)
  integrator = saturating ? clampF(integrator, int_limit) : grown;
  last_measured = measured;
  has_last = true;
  last_output = clampF(without_i + integrator, out_limit);
  return last_output;
}

void VelocityPid::reset() {
  integrator = 0.0f;
  last_measured = 0.0f;
  last_output = 0.0f;
  has_last = false;
}

}  // namespace ssl_fw
