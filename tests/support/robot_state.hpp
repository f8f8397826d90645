// A robot's state for hand-made test states: team, id, position and, where given, velocity and
// heading (the rest default). SI units, field frame F.
#pragma once

#include "ssltool/core/world_state.hpp"

namespace ssl::test {

inline RobotState robot(TeamColor team, int id, Vec2 pos, Vec2 vel = Vec2::Zero(), double orientation = 0.0) {
  RobotState r;
  r.team = team;
  r.id = id;
  r.pos = pos;
  r.vel = vel;
  r.orientation = orientation;
  return r;
}

}  // namespace ssl::test
