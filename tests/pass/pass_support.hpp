// Shared by the pass tests: world states built by hand and the default setup.
#pragma once

#include <vector>

#include "ssltool/core/world_state.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/pass/pass_context.hpp"

namespace ssl::test {

/// The defaults (Division A), our limits for both teams, attacking +x.
inline PassSetup defaultPassSetup() {
  const Params p = Params::defaults();
  return PassSetup{p.pass, p.ball, p.robot, p.robot, 0.0, p.field, 1.0};
}

inline RobotState robot(TeamColor team, int id, Vec2 pos, Vec2 vel = Vec2::Zero(), bool goalie = false) {
  RobotState r;
  r.team = team;
  r.id = id;
  r.pos = pos;
  r.vel = vel;
  r.goalie = goalie;
  return r;
}

/// Blue ours, the ball at `ball`, our carrier (id 0) just behind it, then `ours` (ids 1..) and
/// `theirs` (yellow, ids 0..).
inline WorldState passState(Vec2 ball, const std::vector<Vec2>& ours, const std::vector<Vec2>& theirs) {
  WorldState s;
  s.ours = TeamColor::kBlue;
  s.ball = BallState{ball, Vec2::Zero()};
  s.robots.push_back(robot(TeamColor::kBlue, 0, ball - Vec2(0.115, 0.0)));
  for (std::size_t k = 0; k < ours.size(); ++k) s.robots.push_back(robot(TeamColor::kBlue, static_cast<int>(k + 1), ours[k]));
  for (std::size_t k = 0; k < theirs.size(); ++k) s.robots.push_back(robot(TeamColor::kYellow, static_cast<int>(k), theirs[k]));
  return s;
}

inline PassFrame frameOf(const PassSetup& setup, const WorldState& state) {
  return makePassFrame(makePassContext(setup, state, 0, "test: "), 1);
}

/// A Division A 11 v 11 state, blue ours attacking +x, the ball at our robot 6 in midfield.
inline WorldState elevenVersusEleven() {
  WorldState s;
  s.ours = TeamColor::kBlue;
  s.ball = BallState{Vec2(0.4, -0.5), Vec2::Zero()};
  const std::vector<Vec2> ours = {{-5.6, 0.0}, {-3.5, -1.5}, {-3.6, 1.6}, {-1.8, 0.3}, {-1.0, 2.8}, {-0.8, -2.9},
                                  {0.29, -0.5}, {2.2, -3.2}, {2.8, 1.0}, {3.9, 2.7}, {4.3, -1.7}};
  const std::vector<Vec2> theirs = {{5.6, 0.1}, {4.6, -0.8}, {4.5, 0.9}, {3.0, -1.9}, {3.2, 2.1}, {1.6, 0.2},
                                    {1.2, -2.4}, {0.9, 3.0}, {-0.6, -1.2}, {-1.5, 1.2}, {-2.6, -0.2}};
  for (std::size_t k = 0; k < ours.size(); ++k) {
    s.robots.push_back(robot(TeamColor::kBlue, static_cast<int>(k), ours[k], Vec2(0.1 * static_cast<double>(k % 3), -0.1 * static_cast<double>(k % 2)), k == 0));
  }
  for (std::size_t k = 0; k < theirs.size(); ++k) {
    s.robots.push_back(robot(TeamColor::kYellow, static_cast<int>(k), theirs[k], Vec2(-0.2 * static_cast<double>(k % 2), 0.1 * static_cast<double>(k % 3)), k == 0));
  }
  return s;
}

}  // namespace ssl::test
