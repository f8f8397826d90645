// Cheap exact bounds on a robot's time to a point, for the pass fields (pass/pass_cells.hpp), where
// the full prediction (model/robot_motion_2d.hpp, predict/pursuit.hpp) per cell and robot would be
// about a hundred times too slow.
//
// Lower bound: a robot that starts at speed u and keeps |v| ≤ v_max, |a| ≤ a_max has speed at most
// min(max(u, v_max), u + a_max·t) at time t in any direction, so it covers a distance r no sooner than
// the straight run that accelerates at a_max to v_max and arrives at any speed. It bounds every
// trajectory within those limits (planMotion2D's, the pursuit's and the interception's among them),
// from below. Upper bound: one trajectory that keeps the limits and ends at rest on the point: brake
// along the start velocity to rest at a_max, then the straight rest-to-rest run (accelerate, cruise,
// brake). It is a feasible motion, so the time-optimal one is no slower. Units: m, s, m/s, m/s².
// Not modelled: obstacles, rotation, the robot's radius (the caller subtracts its reach).
#pragma once

#include <algorithm>
#include <cmath>

#include "ssltool/core/host_device.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/model/robot_params.hpp"

namespace ssl {

/// The least time to cover `distance` [m] from speed `speed0` ≥ 0 [m/s] within `limits`, arriving at
/// any speed [s]; 0 for distance ≤ 0.
SSL_HD inline double reachTimeLowerBound(double distance, double speed0, const RobotParams& limits) {
  if (!(distance > 0)) return 0.0;
  const double a = limits.a_max;
  const double cap = std::max(limits.v_max, speed0);  // a start over v_max is never faster than itself
  const double u = std::min(speed0, cap);
  const double d_acc = (cap * cap - u * u) / (2.0 * a);
  if (distance <= d_acc) return 2.0 * distance / (u + std::sqrt(u * u + 2.0 * a * distance));  // accelerating
  return (cap - u) / a + (distance - d_acc) / cap;                                                // at the cap
}

/// The farthest distance [m] a robot starting at speed `speed0` can be from its start after `t` [s]
/// within `limits` (the inverse of reachTimeLowerBound).
SSL_HD inline double reachDistanceUpperBound(double t, double speed0, const RobotParams& limits) {
  if (!(t > 0)) return 0.0;
  const double a = limits.a_max;
  const double cap = std::max(limits.v_max, speed0);
  const double t_acc = (cap - speed0) / a;
  if (t <= t_acc) return speed0 * t + 0.5 * a * t * t;
  return speed0 * t_acc + 0.5 * a * t_acc * t_acc + cap * (t - t_acc);
}

/// The straight rest-to-rest run over `distance` [s].
SSL_HD inline double restToRestTime(double distance, const RobotParams& limits) {
  if (!(distance > 0)) return 0.0;
  const double v = limits.v_max, a = limits.a_max;
  if (distance <= v * v / a) return 2.0 * std::sqrt(distance / a);  // triangle
  return distance / v + v / a;                                       // trapezoid
}

/// A time [s] in which a robot at `pos_F` moving at `vel_F` can stand still on `target_F` within
/// `limits`: brake to rest, then the straight run.
SSL_HD inline double arrivalTimeUpperBound(const Vec2& pos_F, const Vec2& vel_F, const Vec2& target_F,
                                           const RobotParams& limits) {
  const double speed = vel_F.norm();
  const double t_brake = speed / limits.a_max;
  const Vec2 stop_F = pos_F + (0.5 * t_brake) * vel_F;  // braking distance speed²/(2a) along vel
  return t_brake + restToRestTime((target_F - stop_F).norm(), limits);
}

}  // namespace ssl
