// A team's AI as the match loop (match/match.hpp) drives it: each frame, from the world state its
// tracker sees (and the referee's last word), an order for each of its robots. Two baselines live
// here (strategy/baseline_ai.hpp); the paper's three-layer AI comes next (issue #19).
//
// Frames: the field frame F of the state; which goal a team attacks is given once, at construction
// (TeamSide). Orders are in the field frame: what a robot's drive is to follow until the next frame
// (the simulator applies its acceleration limits), and whether it kicks when the ball is at its front.
#pragma once

#include <string_view>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"

namespace ssl {

/// What a kick is for: the match report counts shots and passes (match/match.hpp).
enum class KickIntent { kShot, kPass, kClear };

/// What one robot is told for the next frame.
struct RobotOrder {
  int id = 0;
  Vec2 v_F = Vec2::Zero();  ///< the velocity to follow [m/s]
  double omega = 0;         ///< [rad/s], CCW
  double kick_speed = 0;    ///< > 0: kick at this speed [m/s] once the ball is at the front
  bool chip = false;        ///< the kick is a chip
  bool dribbler = false;
  KickIntent intent = KickIntent::kShot;  ///< what the kick is for
};

/// Which team an AI plays, and where.
struct TeamSide {
  TeamColor us = TeamColor::kBlue;
  /// +1 when the team attacks the goal at +x (defends −x), −1 otherwise.
  double attack_sign = 1;
  Vec2 opponentGoal(const FieldGeometry& field) const { return {attack_sign * 0.5 * field.length, 0}; }
  Vec2 ownGoal(const FieldGeometry& field) const { return {-attack_sign * 0.5 * field.length, 0}; }
};

class TeamAi {
 public:
  virtual ~TeamAi() = default;
  /// The name the match report gives the team ("chaser", "idle", "ssltool", a Lua file's).
  virtual std::string_view name() const = 0;
  /// The orders of one frame: at most one per robot of ours in `state`; a robot without one stops.
  virtual std::vector<RobotOrder> decide(const WorldState& state) = 0;
};

}  // namespace ssl
