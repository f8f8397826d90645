// The definitions of ball_model.hpp's SSL_HD functions: the one source of the ball model for the
// host and the CUDA device. Included by model/ball_model.hpp; include that header, not this one.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"

namespace ssl {
namespace detail::ball_model {

// Case: sliding (0 ≤ t ≤ switch_time). Uniform deceleration from speed0.
SSL_HD inline double distanceSliding(const BallPhases& ph, const BallParams& p, double t) {
  return ph.speed0 * t + 0.5 * p.acc_slide * t * t;
}

// Case: rolling (switch_time < t ≤ stop_time). Uniform deceleration from switch_speed.
SSL_HD inline double distanceRolling(const BallPhases& ph, const BallParams& p, double t) {
  const double tr = t - ph.switch_time;
  return ph.switch_distance + ph.switch_speed * tr + 0.5 * p.acc_roll * tr * tr;
}

// Time to cover `s` from speed `u` with deceleration `acc` < 0, given that it is covered before the
// stop (s ≤ u²/(2|acc|)). The form 2s/(u + √(u² + 2·acc·s)) has no cancellation for small s.
SSL_HD inline double timeUniformDeceleration(double u, double acc, double s) {
  if (s <= 0) return 0.0;
  const double disc = std::max(0.0, u * u + 2.0 * acc * s);
  const double denom = u + std::sqrt(disc);
  return denom > 0 ? 2.0 * s / denom : 0.0;
}

// Case: the distance is reached while sliding.
SSL_HD inline double timeSliding(const BallPhases& ph, const BallParams& p, double s) {
  return timeUniformDeceleration(ph.speed0, p.acc_slide, s);
}

// Case: the distance is reached while rolling.
SSL_HD inline double timeRolling(const BallPhases& ph, const BallParams& p, double s) {
  return ph.switch_time + timeUniformDeceleration(ph.switch_speed, p.acc_roll, s - ph.switch_distance);
}

}  // namespace detail::ball_model

SSL_HD inline BallPhases ballPhases(const BallParams& params, double speed0) {
  SSL_DEMAND(std::isfinite(speed0) && speed0 >= 0);
  return ballPhasesFrom(params, speed0, params.k_switch * speed0);
}

SSL_HD inline BallPhases ballPhasesFrom(const BallParams& params, double speed0, double switch_speed) {
  SSL_DEMAND(std::isfinite(speed0) && speed0 >= 0 && switch_speed >= 0);
  SSL_DEMAND(params.acc_slide < 0 && params.acc_roll < 0);
  BallPhases ph;
  ph.speed0 = speed0;
  ph.switch_speed = std::min(switch_speed, speed0);
  ph.switch_time = (speed0 - ph.switch_speed) / -params.acc_slide;
  ph.switch_distance = 0.5 * (speed0 + ph.switch_speed) * ph.switch_time;
  const double roll_time = ph.switch_speed / -params.acc_roll;
  ph.stop_time = ph.switch_time + roll_time;
  ph.stop_distance = ph.switch_distance + 0.5 * ph.switch_speed * roll_time;
  return ph;
}

SSL_HD inline double ballDistanceAt(const BallPhases& ph, const BallParams& params, double t) {
  if (t <= 0) return 0.0;
  if (t <= ph.switch_time) return detail::ball_model::distanceSliding(ph, params, t);
  if (t < ph.stop_time) return detail::ball_model::distanceRolling(ph, params, t);
  return ph.stop_distance;
}

SSL_HD inline double ballSpeedAt(const BallPhases& ph, const BallParams& params, double t) {
  if (t <= 0) return ph.speed0;
  if (t <= ph.switch_time) return ph.speed0 + params.acc_slide * t;
  if (t < ph.stop_time) return std::max(0.0, ph.switch_speed + params.acc_roll * (t - ph.switch_time));
  return 0.0;
}

SSL_HD inline double ballTimeToTravel(const BallPhases& ph, const BallParams& params, double distance) {
  SSL_DEMAND(!std::isnan(distance));
  if (distance <= 0) return 0.0;
  if (distance > ph.stop_distance) return std::numeric_limits<double>::infinity();
  if (distance <= ph.switch_distance) return detail::ball_model::timeSliding(ph, params, distance);
  return detail::ball_model::timeRolling(ph, params, distance);
}

}  // namespace ssl
