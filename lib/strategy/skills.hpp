// The skill layer of the ssltool AI: what each role does, as a target and heading for the motion
// layer (strategy/motion.hpp) or a kick. Skills with branches keep their state from frame to frame: a
// branch is entered when its condition holds by skill_hysteresis and kept until it fails by as much.
//   goalie     on the goal line between the ball and the goal centre (where a ball rolling at the goal
//              crosses the line), within the goal; a slow ball in our defence area it clears upfield;
//   attacker   behind the ball on its kick line, then through it with the kick armed: a shot at the
//              clearest goal point when open, else a pass to the best open team-mate ahead, else a
//              dribble (a push) towards the goal;
//   defender   on the line from the ball to our goal centre, at our defence area's edge, spread;
//   supporter  spots ahead of the ball, clear of opponents and with a clear line from the ball.
// Units SI, field frame F.
#pragma once

#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/strategy/strategy_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

enum class AttackBranch { kShoot, kPass, kDribble };

struct AttackChoice {
  AttackBranch branch = AttackBranch::kDribble;
  Vec2 aim = Vec2::Zero();  ///< where the ball is to go
  double kick_speed = 0;    ///< [m/s], 0: a push
  int receiver = -1;        ///< the pass's team-mate id
};

/// A shot is considered from at most this share of the field's length from the goal.
inline constexpr double kShotRangeShare = 0.8;
/// Passes this long at the shortest and longest [m].
inline constexpr double kMinPassLength = 1.0, kMaxPassLength = 5.0;

class AttackerSkill {
 public:
  /// The branch for the ball at `ball` with team-mates `mates` (the keeper left out).
  AttackChoice choose(const WorldState& state, TeamColor us, const Vec2& ball, const std::vector<RobotState>& mates,
                      const FieldGeometry& field, const TeamSide& side, const StrategyParams& params);
  AttackBranch branch() const { return branch_; }

 private:
  AttackBranch branch_ = AttackBranch::kDribble;
  int receiver_ = -1;
};

/// The goal point (centre or towards a post) whose line from `ball` passes farthest from the
/// opponents, with that clearance [m].
std::pair<Vec2, double> bestShot(const WorldState& state, TeamColor us, const Vec2& ball, const FieldGeometry& field,
                                 const TeamSide& side);

/// Where the goalie stands [m].
Vec2 goalieSpot(const std::optional<BallState>& ball, const FieldGeometry& field, const TeamSide& side);

/// The defenders' spots: `count` at our defence area's edge (grown by `grow`), on the line to the ball.
std::vector<Vec2> defenderSpots(const Vec2& ball, int count, const FieldGeometry& field, const TeamSide& side,
                                double grow);

/// The supporters' spots: `count` of a grid ahead of the ball, the best by clearance and line.
std::vector<Vec2> supporterSpots(const WorldState& state, TeamColor us, const Vec2& ball, int count,
                                 const FieldGeometry& field, const TeamSide& side);

/// A kick-off's legal spot: in our half, outside the centre circle (grown by `margin`).
Vec2 kickoffSpot(const Vec2& target, const FieldGeometry& field, const TeamSide& side, double margin);

}  // namespace ssl
