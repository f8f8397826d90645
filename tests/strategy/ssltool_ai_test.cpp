// The ssltool AI's layers on hand-made states (strategy/game_state.hpp, skills.hpp, motion.hpp,
// ssltool_ai.hpp): the branch taken, kept under a small change, left when its condition fails.
#include <catch2/catch.hpp>

#include "ssltool/params/params.hpp"
#include "ssltool/strategy/game_state.hpp"
#include "ssltool/strategy/motion.hpp"
#include "ssltool/strategy/skills.hpp"
#include "ssltool/strategy/ssltool_ai.hpp"
#include "support/robot_state.hpp"

namespace ssl {
namespace {

constexpr TeamSide kBlue{TeamColor::kBlue, 1};

using test::robot;

WorldState withCommand(double t, const std::string& command, Vec2 ball) {
  WorldState s;
  s.t = t;
  s.ball = BallState{ball, Vec2::Zero()};
  s.referee = RefereeInfo{"NORMAL_FIRST_HALF", command, 0, 0};
  return s;
}

TEST_CASE("the game phase follows the commands; a restart is play once the ball moved", "[strategy][ssltool]") {
  GamePhaseTracker tracker(TeamColor::kBlue);
  CHECK(tracker.update(withCommand(0, "HALT", {0, 0})) == GamePhase::kHalt);
  CHECK(tracker.update(withCommand(0.1, "STOP", {0, 0})) == GamePhase::kStop);
  CHECK(tracker.update(withCommand(0.2, "PREPARE_KICKOFF_YELLOW", {0, 0})) == GamePhase::kTheirKickoff);
  CHECK(tracker.update(withCommand(0.3, "NORMAL_START", {0, 0})) == GamePhase::kTheirKickoff);
  CHECK(tracker.update(withCommand(0.4, "NORMAL_START", {0.03, 0})) == GamePhase::kTheirKickoff);  // kept: a small move
  CHECK(tracker.update(withCommand(0.5, "NORMAL_START", {0.2, 0})) == GamePhase::kPlay);           // left: it moved
  CHECK(tracker.update(withCommand(0.6, "DIRECT_FREE_BLUE", {1, 1})) == GamePhase::kOurRestart);
  CHECK(tracker.update(withCommand(0.7, "DIRECT_FREE_YELLOW", {1, 1})) == GamePhase::kTheirRestart);
  CHECK(tracker.update(withCommand(0.7 + kRestartTimeout + 0.1, "DIRECT_FREE_YELLOW", {1, 1})) == GamePhase::kPlay);
}

TEST_CASE("attack and defence switch with hysteresis", "[strategy][ssltool]") {
  const Params p = Params::defaults();
  PossessionTracker tracker;
  WorldState s;
  s.ball = BallState{{0, 0}, Vec2::Zero()};
  s.robots = {robot(TeamColor::kBlue, 1, {-0.5, 0}), robot(TeamColor::kYellow, 1, {2, 0})};
  CHECK(tracker.update(s, TeamColor::kBlue, p.robot, 0.15) == Possession::kUs);
  s.robots[1].pos = {0.48, 0};  // nearly as near: kept
  CHECK(tracker.update(s, TeamColor::kBlue, p.robot, 0.15) == Possession::kUs);
  s.robots[1].pos = {0.1, 0};  // clearly nearer: left
  CHECK(tracker.update(s, TeamColor::kBlue, p.robot, 0.15) == Possession::kThem);
}

TEST_CASE("the attacker shoots when open, keeps shooting within the hysteresis, passes when blocked",
          "[strategy][ssltool]") {
  const Params p = Params::defaults();
  AttackerSkill skill;
  WorldState s;
  const Vec2 ball(2, 0);
  s.ball = BallState{ball, Vec2::Zero()};
  // One opponent 0.5 m off every shot line: open.
  s.robots = {robot(TeamColor::kYellow, 1, {4, 1.5})};
  std::vector<RobotState> mates = {robot(TeamColor::kBlue, 2, {2, -2.5})};
  CHECK(skill.choose(s, TeamColor::kBlue, ball, mates, p.field, kBlue, p.strategy).branch == AttackBranch::kShoot);
  // Every shot line blocked: the opponent in front of the ball, the pass to the mate clear.
  s.robots = {robot(TeamColor::kYellow, 1, {2.4, 0}), robot(TeamColor::kYellow, 2, {2.4, 0.25}),
              robot(TeamColor::kYellow, 3, {2.4, -0.25})};
  const AttackChoice pass = skill.choose(s, TeamColor::kBlue, ball, mates, p.field, kBlue, p.strategy);
  CHECK(pass.branch == AttackBranch::kPass);
  CHECK(pass.receiver == 2);
  CHECK(pass.kick_speed <= p.strategy.max_kick_speed);
  // The mate out of reach: dribble.
  mates[0].pos = {-4, 0};
  CHECK(skill.choose(s, TeamColor::kBlue, ball, mates, p.field, kBlue, p.strategy).branch == AttackBranch::kDribble);
}

TEST_CASE("a kick's speed leaves room for the kicker's own motion", "[strategy][ssltool]") {
  const Params p = Params::defaults();
  const SkillContext context{p.field, kBlue, p.robot, p.strategy, p.pass};
  RobotState self = robot(TeamColor::kBlue, 1, {0, 0});
  RobotOrder order;
  CHECK(kickSpeedWithin(context, self, order, 5.0) == Approx(5.0));
  CHECK(kickSpeedWithin(context, self, order, 9.0) == Approx(p.strategy.max_kick_speed));
  self.vel = {1.5, 0};
  CHECK(kickSpeedWithin(context, self, order, 9.0) == Approx(p.strategy.max_kick_speed - 1.5));
  order.v_F = {0, 2.0};
  order.omega = 3;
  CHECK(kickSpeedWithin(context, self, order, 9.0) ==
        Approx(p.strategy.max_kick_speed - 2.0 - 3 * p.field.robot_radius));
  self.vel = {10, 0};
  CHECK(kickSpeedWithin(context, self, order, 9.0) == 0);
}

TEST_CASE("the crash guard cuts our closing speed on a near opponent, and only that", "[strategy][ssltool]") {
  WorldState s;
  const RobotState self = robot(TeamColor::kBlue, 1, {0, 0});
  s.robots = {self, robot(TeamColor::kYellow, 1, {0.4, 0}), robot(TeamColor::kBlue, 2, {0, 0.3})};
  // Straight at the opponent at 3 m/s: 1.3 m/s left along the line.
  CHECK(crashSafeVelocity(s, self, {3, 0}).x() == Approx(kCrashClosingSpeed_mps));
  // Across the line: untouched; at our own team-mate: untouched.
  CHECK(crashSafeVelocity(s, self, {0, 3}).y() == Approx(3));
  CHECK(crashSafeVelocity(s, self, {0, 3}).x() == Approx(0).margin(1e-12));
  // The opponent coming at us: our own approach may add only what keeps the difference within the limit.
  s.robots[1].vel = {-1.0, 0};
  CHECK(crashSafeVelocity(s, self, {3, 0}).x() == Approx(kCrashClosingSpeed_mps - 1.0));
  // Far away: untouched.
  s.robots[1].pos = {kCrashGuardDistance_m + 0.1, 0};
  CHECK(crashSafeVelocity(s, self, {3, 0}).x() == Approx(3));
}

TEST_CASE("a target the field's edge pulls into the ball's disc goes to the disc's rim inside the field",
          "[strategy][ssltool]") {
  const Params p = Params::defaults();
  MotionLimits limits;
  limits.ball_clearance = 0.74;
  // A corner kick's ball 0.2 m from the goal line and the touch line; the target behind it, off the field.
  const Vec2 corner(0.5 * p.field.length - 0.2, -0.5 * p.field.width + 0.2);
  const BallState ball{corner, Vec2::Zero()};
  const Vec2 wanted = corner + Vec2(0.79, 0);
  const Vec2 t = legalTarget(wanted, p.field, kBlue, limits, ball, p.strategy.defense_margin);
  CHECK((t - corner).norm() >= limits.ball_clearance);
  CHECK(std::abs(t.x()) <= 0.5 * p.field.length);
  CHECK(std::abs(t.y()) <= 0.5 * p.field.width);
  // Nowhere near an edge: the disc's rule alone, the target moved straight out.
  const BallState mid{{0, 0}, Vec2::Zero()};
  const Vec2 m = legalTarget({0.3, 0}, p.field, kBlue, limits, mid, p.strategy.defense_margin);
  CHECK(m.x() == Approx(limits.ball_clearance));
  CHECK(m.y() == Approx(0).margin(1e-12));
}

TEST_CASE("the goalie stays within the goal; defenders stand outside our defence area", "[strategy][ssltool]") {
  const Params p = Params::defaults();
  const Vec2 goalie = goalieSpot(BallState{{-3, 2.5}, Vec2::Zero()}, p.field, kBlue);
  CHECK(std::abs(goalie.y()) <= 0.5 * p.field.goal_width);
  CHECK(goalie.x() > -0.5 * p.field.length);
  for (const Vec2& d : defenderSpots({-2, 1}, 3, p.field, kBlue, p.field.robot_radius + 0.1))
    CHECK_FALSE(inDefenseArea(d, p.field, kBlue, true, p.field.robot_radius));
}

TEST_CASE("in STOP every order is slow and no robot is sent at the ball; HALT stops all", "[strategy][ssltool]") {
  const Params p = Params::defaults();
  auto ai = makeSsltoolAi(kBlue, p.field, p.robot, p.strategy, p.pass);
  WorldState s = withCommand(0, "STOP", {0, 0});
  s.robots = {robot(TeamColor::kBlue, 0, {-5, 0}), robot(TeamColor::kBlue, 1, {-0.3, 0}),
              robot(TeamColor::kBlue, 2, {-3, 2}), robot(TeamColor::kYellow, 0, {2, 0})};
  const std::vector<RobotOrder> orders = ai->decide(s);
  REQUIRE(orders.size() == 3);
  for (const RobotOrder& o : orders) {
    CHECK(o.v_F.norm() <= p.strategy.stop_speed + 1e-9);
    CHECK(o.kick_speed == 0);
  }
  // The robot 0.3 m from the ball moves away from it.
  for (const RobotOrder& o : orders)
    if (o.id == 1) CHECK(o.v_F.x() < 0);
  CHECK(ai->decide(withCommand(0.1, "HALT", {0, 0})).empty());
}

}  // namespace
}  // namespace ssl
