// The role layer of the ssltool AI (the paper's multi-robot execution): the tactic's roles and their
// spots from the game phase and the possession, matched to our robots by strategy/role_assignment.hpp
// (costs: the 2D model's lower-bound arrival times at each role's spot, the keeper's role the
// referee's goalkeeper's alone), with the previous frame's roles as its hysteresis.
// Units SI, field frame F.
#pragma once

#include <map>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/strategy/game_state.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

enum class Role { kKeeper, kAttacker, kDefender, kSupporter };

/// One robot's role: which, its index among that role's robots (0 ...) and the spot it was matched on.
struct RoleOf {
  Role role = Role::kSupporter;
  int index = 0;
  Vec2 spot = Vec2::Zero();
};

/// How many defenders the tactic wants of `robots` field players (less the keeper and the attacker).
int defenderCount(int field_players, Possession possession);

class RoleLayer {
 public:
  RoleLayer(TeamSide side, FieldGeometry field, RobotParams robot, double keep_margin)
      : side_(side), field_(field), robot_(robot), keep_margin_(keep_margin) {}

  /// Our robots' roles by id: the goalkeeper `keeper_id` (−1: none) the keeper, the robot first at
  /// the ball the attacker, the defenders' and supporters' spots from `defender_spots` and `supporter_spots`.
  std::map<int, RoleOf> assign(const WorldState& state, int keeper_id, const std::vector<Vec2>& defender_spots,
                               const std::vector<Vec2>& supporter_spots);

 private:
  TeamSide side_;
  FieldGeometry field_;
  RobotParams robot_;
  double keep_margin_;
  std::map<int, int> previous_;  ///< robot id -> its role id (Role × 16 + index) last frame
};

}  // namespace ssl
