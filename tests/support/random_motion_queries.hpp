// Seeded random 2D robot motion queries, the distribution of model_bench's 2D benchmark and of the
// 2D reference comparison (issue #16): v_max 1..4 m/s, a_max 1..6 m/s², positions ±6 m, start and
// target velocities ±3 m/s per axis (the target scaled into v_max), so about 44 % start over v_max.
#pragma once

#include <random>

#include "ssltool/core/vec2.hpp"
#include "ssltool/model/robot_params.hpp"

namespace ssl::test {

struct RobotMotionQuery {
  Vec2 p0, v0, pt, vt;  ///< [m], [m/s]
  RobotParams robot;
};

inline RobotMotionQuery randomRobotMotionQuery(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-6.0, 6.0), vel(-3.0, 3.0), vmax(1.0, 4.0), amax(1.0, 6.0),
      unit(0.0, 1.0);
  RobotMotionQuery q;
  q.robot = {vmax(rng), amax(rng)};
  q.p0 = {pos(rng), pos(rng)};
  q.pt = {pos(rng), pos(rng)};
  q.v0 = {vel(rng), vel(rng)};
  q.vt = {vel(rng), vel(rng)};
  if (q.vt.norm() > q.robot.v_max) q.vt *= unit(rng) * q.robot.v_max / q.vt.norm();
  return q;
}

}  // namespace ssl::test
