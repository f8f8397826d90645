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
#include "ssltool/model/robot_params.hpp"
#include "ssltool/pass/pass_params.hpp"
#include "ssltool/strategy/game_state.hpp"
#include "ssltool/strategy/motion.hpp"
#include "ssltool/strategy/strategy_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

/// What every skill of a team reads besides the state: the field, the team's side, its robots' limits
/// and the strategy section.
struct SkillContext {
  FieldGeometry field;
  TeamSide side;
  RobotParams robot;
  StrategyParams params;
  PassParams pass;  ///< the chip's angle and speed
};

/// The kick speed that keeps the ball within the strategy's max_kick_speed once the kicker's own
/// motion is added (the ball leaves at the front's velocity plus the kick): `wanted` less the speed
/// of the robot's front, from its tracked and its ordered velocity and its turn rate [m/s], ≥ 0.
double kickSpeedWithin(const SkillContext& context, const RobotState& self, const RobotOrder& order, double wanted);

/// The attacker pushes on once this near its kick line behind the ball [m].
inline constexpr double kAligned_m = 0.08;


/// The kick skill: behind the ball on the line from `aim` through it (rounding the ball on its side
/// when in front of it), then through it with the kick armed at `kick_speed` (0: a push). Its order
/// may enter the opponents' defence area (the ball may lie at its edge).
RobotOrder kickThrough(const SkillContext& context, const WorldState& state, const RobotState& self, const Vec2& aim,
                       double kick_speed, MotionLimits limits);

/// A kick-off's positions keep this much more than the rules (own half, centre circle) [m].
inline constexpr double kKickoffMargin_m = 0.1;
/// The wait skill's spot keeps this much beyond the ball's disc [m].
inline constexpr double kWaitMargin_m = 0.05;

/// The wait skill, where the game does not let `self` touch the ball: behind it on the line from
/// `aim` through it, outside the ball's disc (limits.ball_clearance) by kWaitMargin_m; at our
/// kick-off at behind_ball, in our half; at theirs in our half outside the centre circle.
RobotOrder waitBehindBall(const SkillContext& context, const WorldState& state, const RobotState& self,
                          const Vec2& aim, GamePhase phase, MotionLimits limits);

/// A ball slower than this is not coming: the receiver waits at its spot [m/s].
inline constexpr double kReceiveMinSpeed_mps = 0.3;

/// The receive skill: with the ball rolling towards `self` (faster than kReceiveMinSpeed_mps, closing),
/// onto the ball's path at the point nearest `self`, facing the ball, the dribbler on; else at `wait`
/// facing the ball, the dribbler on.
RobotOrder receiveBall(const SkillContext& context, const WorldState& state, const RobotState& self, const Vec2& wait,
                       const MotionLimits& limits);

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
