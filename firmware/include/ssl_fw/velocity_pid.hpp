// The robot's velocity loop: a PID on one velocity axis (body x, body y or a wheel), fed back with
// the IMU-integrated linear velocity and run at the control rate (1 kHz).
//
// u = kp·e + I + kd·d, e = setpoint − measured, I = clamp(I + ki·e·dt, ±integrator_limit) (held,
// not grown, while u saturates in the direction of e: anti-windup), d = −d(measured)/dt (on the
// measurement, so a setpoint step gives no derivative kick), u clamped to ±output_limit. The
// integrator is kept in output units. Freestanding: float, no heap, no exceptions.
#pragma once

namespace ssl_fw {

struct PidGains {
  float kp;        ///< proportional gain (output per unit of error), ≥ 0
  float ki_per_s;  ///< integral gain (output per unit of error per s), ≥ 0
  float kd_s;      ///< derivative gain (output per unit of error rate, s), ≥ 0
};

/// One PID loop: gains, clamps and state. Aggregate: `VelocityPid pid{{2.0f, 20.0f, 0.0f}, 1.0f, 5.0f};`
struct VelocityPid {
  PidGains gains;
  float integrator_limit;  ///< |I| ≤ this (output units), ≥ 0
  float output_limit;      ///< |u| ≤ this (output units), > 0
  float integrator = 0.0f;      ///< state: I (output units)
  float last_measured = 0.0f;   ///< state: the previous measurement
  float last_output = 0.0f;     ///< state: the previous output
  bool has_last = false;        ///< state: false until the first step (no derivative on it)

  /// One control period: the output for `setpoint` and `measured` after `dt_s` seconds.
  /// A non-finite input or dt ≤ 0 changes no state and returns the previous output.
  float step(float setpoint, float measured, float dt_s);

  /// Clears the state (integrator, history), keeping gains and clamps.
  void reset();
};

}  // namespace ssl_fw
