#include "ssltool/strategy/ssltool_ai.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "ssltool/core/angles.hpp"

#include "ssltool/strategy/motion.hpp"
#include "ssltool/strategy/roles.hpp"
#include "ssltool/strategy/skills.hpp"

namespace ssl {
namespace {

/// The crash guard's velocity may not take a robot into our defence area within this [s].
constexpr double kAreaLookahead_s = 0.15;
/// A ball slower than this in our defence area is the goalie's to clear [m/s].
constexpr double kClearSpeed_mps = 0.5;

double headingOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

class SsltoolAi final : public TeamAi {
 public:
  SsltoolAi(const TeamSide& side, const FieldGeometry& field, const RobotParams& robot, const StrategyParams& params,
            const PassParams& pass)
      : side_(side), field_(field), robot_(robot), params_(params), phase_(side.us),
        roles_(side, field, robot, params.role_keep_margin), context_{field, side, robot, params, pass} {}
  std::string_view name() const override { return "ssltool"; }

  std::vector<RobotOrder> decide(const WorldState& state) override {
    std::vector<RobotOrder> orders;
    const GamePhase phase = phase_.update(state);
    if (phase == GamePhase::kHalt || !state.ball) return orders;  // no order: the robot stops
    const Possession possession = possession_.update(state, side_.us, robot_, params_.possession_margin);
    const Vec2 ball = state.ball->pos;

    int keeper_id = -1;
    if (state.referee) keeper_id = side_.us == TeamColor::kBlue ? state.referee->blue_goalkeeper : state.referee->yellow_goalkeeper;
    std::vector<RobotState> mates;
    int players = 0;
    for (const RobotState& r : state.robots)
      if (r.team == side_.us) {
        if (keeper_id < 0 && r.goalie) keeper_id = r.id;
        if (r.id != keeper_id) ++players;
      }
    const int field_players = std::max(0, players - 1);  // less the attacker
    const int defenders = defenderCount(field_players, possession);
    const double grow = field_.robot_radius + params_.defense_margin + kDefenderOffset_m;
    const std::vector<Vec2> defender_spots = defenderSpots(ball, defenders, field_, side_, grow);
    const std::vector<Vec2> supporter_spots =
        supporterSpots(state, side_.us, ball, field_players - defenders, field_, side_);
    const std::map<int, RoleOf> roles = roles_.assign(state, keeper_id, defender_spots, supporter_spots);
    for (const RobotState& r : state.robots)
      if (r.team == side_.us && r.id != keeper_id && roles.at(r.id).role != Role::kAttacker) mates.push_back(r);

    const bool stop_like = phase == GamePhase::kStop;
    const bool keep_away = stop_like || phase == GamePhase::kTheirRestart || phase == GamePhase::kTheirKickoff;
    const bool kickoff = phase == GamePhase::kOurKickoff || phase == GamePhase::kTheirKickoff;
    for (const RobotState& r : state.robots) {
      if (r.team != side_.us) continue;
      const RoleOf& role = roles.at(r.id);
      MotionLimits limits;
      limits.v_max = stop_like ? params_.stop_speed : robot_.v_max;
      limits.robot_clearance = params_.robot_clearance;
      limits.ball_clearance = keep_away ? params_.stop_ball_clearance + field_.robot_radius : 0.0;
      limits.avoid_defense_area = role.role != Role::kKeeper;
      RobotOrder o;
      switch (role.role) {
        case Role::kKeeper: o = keeper(state, r, phase, limits); break;
        case Role::kAttacker: o = attacker(state, r, phase, mates, limits); break;
        case Role::kDefender:
        case Role::kSupporter: {
          Vec2 target = role.spot;
          if (kickoff) target = kickoffSpot(target, field_, side_, kKickoffMargin_m);
          o = moveTo(state, r, target, headingOf(ball - r.pos), field_, side_, robot_, params_, limits);
          break;
        }
      }
      if (!keep_away) {
        // The crash guard's velocity, unless it would lead into our defence area (the rule that binds harder).
        const Vec2 guarded = crashSafeVelocity(state, r, o.v_F);
        const Vec2 ahead = r.pos + kAreaLookahead_s * guarded;
        const double area_grow = field_.robot_radius + params_.defense_margin;
        if (!limits.avoid_defense_area || !inDefenseArea(ahead, field_, side_, true, area_grow)) o.v_F = guarded;
      }
      if (o.kick_speed > 0) o.kick_speed = kickSpeedWithin(context_, r, o, o.kick_speed);
      orders.push_back(o);
    }
    return orders;
  }

 private:
  /// Defenders stand this much outside the area's grown edge [m].
  static constexpr double kDefenderOffset_m = 0.05;

  RobotOrder keeper(const WorldState& state, const RobotState& r, GamePhase phase, MotionLimits limits) {
    const Vec2 ball = state.ball->pos;
    if (phase == GamePhase::kPlay && state.ball->vel.norm() < kClearSpeed_mps &&
        inDefenseArea(ball, field_, side_, true, 0.0)) {
      // Clear the ball upfield, away from the goal.
      const Vec2 aim = side_.opponentGoal(field_);
      RobotOrder o = kickThrough(context_, state, r, aim, params_.max_kick_speed, limits);
      o.intent = KickIntent::kClear;
      return o;
    }
    const Vec2 spot = goalieSpot(state.ball, field_, side_);
    return moveTo(state, r, spot, headingOf(ball - r.pos), field_, side_, robot_, params_, limits);
  }

  RobotOrder attacker(const WorldState& state, const RobotState& r, GamePhase phase,
                      const std::vector<RobotState>& mates, MotionLimits limits) {
    const Vec2 ball = state.ball->pos;
    const AttackChoice choice = attack_.choose(state, side_.us, ball, mates, field_, side_, params_);
    const bool may_touch = phase == GamePhase::kPlay || phase == GamePhase::kOurRestart;
    const bool ball_in_our_area = inDefenseArea(ball, field_, side_, true, field_.robot_radius);
    if (!may_touch || ball_in_our_area) return waitBehindBall(context_, state, r, choice.aim, phase, limits);
    RobotOrder o = kickThrough(context_, state, r, choice.aim, choice.kick_speed, limits);
    o.dribbler = choice.branch == AttackBranch::kDribble;
    o.intent = choice.branch == AttackBranch::kPass ? KickIntent::kPass : KickIntent::kShot;
    return o;
  }

  TeamSide side_;
  FieldGeometry field_;
  RobotParams robot_;
  StrategyParams params_;
  GamePhaseTracker phase_;
  PossessionTracker possession_;
  RoleLayer roles_;
  AttackerSkill attack_;
  SkillContext context_;
};

}  // namespace

std::unique_ptr<TeamAi> makeSsltoolAi(const TeamSide& side, const FieldGeometry& field, const RobotParams& robot,
                                      const StrategyParams& params, const PassParams& pass) {
  return std::make_unique<SsltoolAi>(side, field, robot, params, pass);
}

}  // namespace ssl
