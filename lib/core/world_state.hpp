// A world state: what the tracker (world/) makes of a vision frame, and what possession
// (predict/possession.hpp) and later the strategy read. SI units, field frame F (core/vec2.hpp):
// positions in m, velocities in m/s, orientations in rad (wrapped to (−π, π], 0 along +x, CCW).
//
// Its JSON schema (core/world_state_json.hpp) is the one `ssltool log export --jsonl` writes and
// `ssltool possession --state` reads.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {

/// The largest robot id: ssl-vision's robot_id, 0..15 per team (the league's patterns; ssl-facts.md §1a).
inline constexpr int kMaxRobotId = 15;

/// The two teams, by the colour of their centre patch (the league's only team identity on the wire).
enum class TeamColor { kYellow, kBlue };

/// "yellow" / "blue".
std::string_view toString(TeamColor team);
/// A robot by team and id.
struct RobotRef {
  TeamColor team = TeamColor::kYellow;
  int id = 0;  ///< 0..kMaxRobotId

  bool operator==(const RobotRef&) const = default;
};

/// The other team.
inline TeamColor opponentOf(TeamColor team) {
  return team == TeamColor::kYellow ? TeamColor::kBlue : TeamColor::kYellow;
}

struct BallState {
  Vec2 pos = Vec2::Zero();  ///< p_FB [m]
  Vec2 vel = Vec2::Zero();  ///< v_FB [m/s]
};

struct RobotState {
  TeamColor team = TeamColor::kYellow;
  int id = 0;                     ///< robot id within its team, 0..kMaxRobotId
  Vec2 pos = Vec2::Zero();        ///< centre of the robot [m]
  Vec2 vel = Vec2::Zero();        ///< [m/s]
  double orientation = 0;         ///< heading of the robot's front (its dribbler) [rad]
  double angular_velocity = 0;    ///< [rad/s], CCW positive
  bool goalie = false;            ///< the team's goalkeeper (from the referee, or given by the user)
};

/// What the referee said last, where the source had referee messages.
struct RefereeInfo {
  std::string stage;          ///< the game controller's Stage name, e.g. "NORMAL_FIRST_HALF"
  std::string command;        ///< the Command name, e.g. "NORMAL_START"
  int yellow_goalkeeper = -1;  ///< TeamInfo.goalkeeper of each team; −1 unknown
  int blue_goalkeeper = -1;
};

struct WorldState {
  double t = 0;                       ///< time of the state [s], in the time base its producer states
  std::optional<TeamColor> ours;      ///< which team is ours, where the reader needs it (possession)
  std::optional<BallState> ball;      ///< none when no ball is seen
  std::vector<RobotState> robots;     ///< robots present, both teams
  std::optional<RefereeInfo> referee;
};

/// Refuses a state outside the bounds of core/bounds.hpp, whichever reader made it: t not within
/// ±kMaxTimestamp_s; a ball or robot position not finite or outside kFieldMultiple × `field` and its
/// boundary; a velocity faster than kMaxSpeed_mps; an orientation beyond kMaxAngle_rad; an angular
/// velocity beyond kMaxAngularSpeed_radps; a robot id outside 0..kMaxRobotId; two robots with the
/// same team and id. `ours` is not required (possession's validation adds that).
/// @throws InputError starting with `label`, naming the key with its index, e.g.
///         "line 3: robots[2].pos: 1e+308,0 m is outside 10 x the field and its boundary (...)".
void validateWorldState(const WorldState& state, const FieldGeometry& field, std::string_view label);

}  // namespace ssl
