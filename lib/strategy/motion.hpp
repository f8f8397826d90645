// The motion layer of the ssltool AI: a velocity order that takes a robot to a target within the
// robot's limits and the game's (the STOP speed), around the other robots, outside our defence area
// (all but the goalie) and, where the game asks, away from the ball.
//
// The velocity points at the target, at most v_max, position_gain × distance and the speed that
// still brakes to rest within the distance (√(2 a d), a_max × kBrakeShare); a robot or ball disc in
// the way turns it onto the nearer tangent of that disc. Targets inside a forbidden zone (a defence
// area grown by the robot radius and margin, the ball's disc) move to its nearest point outside.
// Units SI, field frame F.
#pragma once

#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/strategy/strategy_params.hpp"
#include "ssltool/strategy/team_ai.hpp"

namespace ssl {

/// The share of a_max the braking speed assumes (the simulator's ramps and a frame's delay).
inline constexpr double kBrakeShare = 0.7;

struct MotionLimits {
  double v_max = 0;                 ///< [m/s]
  bool avoid_defense_area = true;   ///< our own defence area (the goalie: false)
  bool avoid_opponent_area = true;  ///< theirs
  double ball_clearance = 0;        ///< > 0: keep the centre this far from the ball [m]
  double robot_clearance = 0;       ///< centres this far apart [m]
};

/// A disc the path must not enter: centre, radius [m].
struct Obstacle {
  Vec2 centre = Vec2::Zero();
  double radius = 0;
};

/// Where the motion takes `self`: robots other than `self` and, where asked, the ball.
std::vector<Obstacle> obstaclesFor(const WorldState& state, const RobotState& self, const MotionLimits& limits);

/// `target` moved out of the forbidden zones (the defence areas as asked, the ball's disc) and into the field.
Vec2 legalTarget(const Vec2& target, const FieldGeometry& field, const TeamSide& side, const MotionLimits& limits,
                 const std::optional<BallState>& ball, double defense_margin);

/// True when `p` lies in our (`own`) or their defence area grown by `grow` [m].
bool inDefenseArea(const Vec2& p, const FieldGeometry& field, const TeamSide& side, bool own, double grow);

/// The order for `self` to `target` facing `heading` [rad] (the order's kick fields zero).
RobotOrder moveTo(const WorldState& state, const RobotState& self, const Vec2& target, double heading,
                  const FieldGeometry& field, const TeamSide& side, const RobotParams& robot,
                  const StrategyParams& params, const MotionLimits& limits);

/// Our closing speed on an opponent stays below this: the rules' crash is a contact faster than
/// 1.5 m/s along the centre line, the faster robot's foul [m/s].
inline constexpr double kCrashClosingSpeed_mps = 1.3;
/// The crash guard looks at opponents whose centres are this near [m].
inline constexpr double kCrashGuardDistance_m = 0.6;

/// `v_F` with its closing speed on each opponent near `self` (their tracked velocity subtracted,
/// along the centre line) cut to kCrashClosingSpeed_mps [m/s].
Vec2 crashSafeVelocity(const WorldState& state, const RobotState& self, const Vec2& v_F);

/// Distance from `p` to the segment a–b [m].
double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b);

/// The smallest distance of the opponents' centres from the segment a–b [m] (+∞ with none).
double lineClearance(const WorldState& state, TeamColor us, const Vec2& a, const Vec2& b);

}  // namespace ssl
