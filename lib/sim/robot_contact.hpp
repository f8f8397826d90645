// A contact between two robots (RobotRef: core/world_state.hpp): what the physics (sim/physics.hpp)
// reports and the referee (sim/referee.hpp) reads. SI units, field frame F.
#pragma once

#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"

namespace ssl {

/// Two robots that began touching, with their velocities just before the impact [m/s].
struct RobotContact {
  RobotRef a, b;
  Vec2 v_a_F = Vec2::Zero();
  Vec2 v_b_F = Vec2::Zero();
};

}  // namespace ssl
