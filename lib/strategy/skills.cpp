#include "ssltool/strategy/skills.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/angles.hpp"

#include "ssltool/strategy/motion.hpp"

namespace ssl {
namespace {

/// The aim points towards the posts: this share of the goal's width off its centre.
constexpr double kAimShare = 0.35;
/// A ball rolling at our goal faster than this is intercepted where it crosses the line [m/s].
constexpr double kShotSpeed_mps = 0.5;
/// The goalie stands this far in front of the goal line (beyond its radius) [m].
constexpr double kGoalieInset_m = 0.02;
/// Supporters' clearance from opponents and line clearance count up to this [m].
constexpr double kClearanceCap_m = 1.5;

double headingOf(const Vec2& v) { return std::atan2(v.y(), v.x()); }

}  // namespace

double kickSpeedWithin(const SkillContext& context, const RobotState& self, const RobotOrder& order, double wanted) {
  const double front = std::max(order.v_F.norm(), self.vel.norm()) +
                       std::max(std::abs(order.omega), std::abs(self.angular_velocity)) * context.field.robot_radius;
  return std::clamp(std::min(wanted, context.params.max_kick_speed - front), 0.0, wanted);
}

RobotOrder kickThrough(const SkillContext& context, const WorldState& state, const RobotState& self, const Vec2& aim,
                       double kick_speed, MotionLimits limits) {
  const StrategyParams& params = context.params;
  const Vec2 ball = state.ball ? state.ball->pos : self.pos;
  const Vec2 to_aim = aim - ball;
  const Vec2 dir = to_aim.norm() > 1e-6 ? Vec2(to_aim.normalized()) : Vec2(context.side.attack_sign, 0);
  const Vec2 normal(-dir.y(), dir.x());
  const Vec2 from_ball = self.pos - ball;
  const double along = from_ball.dot(dir), across = from_ball.dot(normal);
  RobotOrder o;
  if (along < 0 && std::abs(across) < kAligned_m && along > -2 * params.behind_ball) {
    o.id = self.id;
    o.v_F = params.push_speed * dir + params.position_gain * (-across) * normal;
    o.omega = std::clamp(params.heading_gain * wrapAngle(headingOf(dir) - self.orientation), -params.max_omega,
                         params.max_omega);
    o.kick_speed = kick_speed;
    return o;
  }
  Vec2 target = ball - params.behind_ball * dir;
  if (along > -0.5 * params.behind_ball) {
    // In front of the ball or beside it: round it on its side.
    const Vec2 side_dir = across >= 0 ? normal : Vec2(-normal);
    target = ball + 2 * context.field.robot_radius * side_dir - params.behind_ball * dir;
  }
  limits.avoid_opponent_area = false;
  return moveTo(state, self, target, headingOf(dir), context.field, context.side, context.robot, params, limits);
}

RobotOrder waitBehindBall(const SkillContext& context, const WorldState& state, const RobotState& self,
                          const Vec2& aim, GamePhase phase, MotionLimits limits) {
  const StrategyParams& params = context.params;
  const Vec2 ball = state.ball ? state.ball->pos : self.pos;
  const Vec2 to_aim = aim - ball;
  const Vec2 dir = to_aim.norm() > 1e-6 ? Vec2(to_aim.normalized()) : Vec2(context.side.attack_sign, 0);
  Vec2 target = ball - std::max(params.behind_ball, limits.ball_clearance + kWaitMargin_m) * dir;
  if (phase == GamePhase::kOurKickoff) {
    limits.ball_clearance = params.behind_ball - kWaitMargin_m;
    target = ball - params.behind_ball * dir;
    const double r = context.field.robot_radius;
    if (context.side.attack_sign * target.x() > -r) target.x() = -context.side.attack_sign * r;
  } else if (phase == GamePhase::kTheirKickoff) {
    target = kickoffSpot(target, context.field, context.side, kKickoffMargin_m);
  }
  return moveTo(state, self, target, headingOf(dir), context.field, context.side, context.robot, params, limits);
}

RobotOrder receiveBall(const SkillContext& context, const WorldState& state, const RobotState& self, const Vec2& wait,
                       const MotionLimits& limits) {
  Vec2 target = wait;
  Vec2 face = wait + Vec2(context.side.attack_sign, 0);
  if (state.ball) {
    const Vec2 ball = state.ball->pos, v = state.ball->vel;
    face = ball;
    const double speed = v.norm();
    if (speed > kReceiveMinSpeed_mps && v.dot(self.pos - ball) > 0) {
      const Vec2 dir = v / speed;
      target = ball + std::max(0.0, (self.pos - ball).dot(dir)) * dir;
    }
  }
  RobotOrder o = moveTo(state, self, target, headingOf(face - self.pos), context.field, context.side, context.robot,
                        context.params, limits);
  o.dribbler = true;
  return o;
}

std::pair<Vec2, double> bestShot(const WorldState& state, TeamColor us, const Vec2& ball, const FieldGeometry& field,
                                 const TeamSide& side) {
  const Vec2 centre = side.opponentGoal(field);
  Vec2 best = centre;
  double best_clearance = -1;
  for (double share : {0.0, -kAimShare, kAimShare}) {
    const Vec2 aim = centre + Vec2(0, share * field.goal_width);
    const double c = lineClearance(state, us, ball, aim);
    if (c > best_clearance + 1e-9) {
      best_clearance = c;
      best = aim;
    }
  }
  return {best, best_clearance};
}

AttackChoice AttackerSkill::choose(const WorldState& state, TeamColor us, const Vec2& ball,
                                   const std::vector<RobotState>& mates, const FieldGeometry& field,
                                   const TeamSide& side, const StrategyParams& params) {
  const double h = params.skill_hysteresis;
  const auto [shot_aim, shot_clear] = bestShot(state, us, ball, field, side);
  const bool in_range = (shot_aim - ball).norm() < kShotRangeShare * field.length;
  const double shot_need = params.shot_open + (branch_ == AttackBranch::kShoot ? -h : h);
  if (in_range && shot_clear >= shot_need) {
    branch_ = AttackBranch::kShoot;
    receiver_ = -1;
    return {AttackBranch::kShoot, shot_aim, params.max_kick_speed, -1};
  }
  // The best pass: the open team-mate ahead whose own shot is clearest (the current one kept within h).
  const RobotState* best = nullptr;
  double best_score = -std::numeric_limits<double>::infinity();
  for (const RobotState& m : mates) {
    const double length = (m.pos - ball).norm();
    if (length < kMinPassLength || length > kMaxPassLength) continue;
    if (side.attack_sign * (m.pos.x() - ball.x()) < -kMinPassLength) continue;  // not backwards
    const bool current = branch_ == AttackBranch::kPass && receiver_ == m.id;
    if (lineClearance(state, us, ball, m.pos) < params.pass_open + (current ? -h : h)) continue;
    const double score = std::min(bestShot(state, us, m.pos, field, side).second, kClearanceCap_m) +
                         (current ? h : 0.0) + 0.1 * side.attack_sign * m.pos.x();
    if (score > best_score) {
      best_score = score;
      best = &m;
    }
  }
  if (best) {
    branch_ = AttackBranch::kPass;
    receiver_ = best->id;
    const double length = (best->pos - ball).norm();
    const double speed = std::min(params.max_kick_speed, params.min_pass_kick_speed + params.pass_kick_speed * length);
    return {AttackBranch::kPass, best->pos, speed, best->id};
  }
  branch_ = AttackBranch::kDribble;
  receiver_ = -1;
  return {AttackBranch::kDribble, shot_aim, 0.0, -1};
}

Vec2 goalieSpot(const std::optional<BallState>& ball, const FieldGeometry& field, const TeamSide& side) {
  const Vec2 goal = side.ownGoal(field);
  const double x = goal.x() + side.attack_sign * (field.robot_radius + kGoalieInset_m);
  const double y_max = std::max(0.0, 0.5 * field.goal_width - 0.5 * field.robot_radius);
  if (!ball) return {x, 0};
  double y = 0;
  const Vec2 toward = goal - ball->pos;
  const double closing = ball->vel.dot(Vec2(-side.attack_sign, 0));
  if (closing > kShotSpeed_mps) {
    const double t = (x - ball->pos.x()) / ball->vel.x();
    y = ball->pos.y() + t * ball->vel.y();
  } else if (std::abs(toward.x()) > 1e-6) {
    // On the line from the ball to the goal centre, at the goalie's x.
    const double s = (x - ball->pos.x()) / (goal.x() - ball->pos.x());
    y = ball->pos.y() + s * (goal.y() - ball->pos.y());
  } else {
    y = ball->pos.y();
  }
  return {x, std::clamp(y, -y_max, y_max)};
}

std::vector<Vec2> defenderSpots(const Vec2& ball, int count, const FieldGeometry& field, const TeamSide& side,
                                double grow) {
  std::vector<Vec2> spots;
  if (count <= 0) return spots;
  const Vec2 goal = side.ownGoal(field);
  Vec2 dir = ball - goal;
  if (side.attack_sign * dir.x() < 0.05) dir.x() = side.attack_sign * 0.05;  // a ball beside the goal
  dir.normalize();
  const double depth = field.defense_depth + grow, half_width = 0.5 * field.defense_width + grow;
  const double fx = side.attack_sign * dir.x();
  double s = depth / fx;
  if (std::abs(dir.y()) > 1e-9) s = std::min(s, half_width / std::abs(dir.y()));
  const Vec2 centre = goal + s * dir;
  const Vec2 tangent(-dir.y(), dir.x());
  const double spacing = 2.4 * field.robot_radius;
  for (int i = 0; i < count; ++i) spots.push_back(centre + (i - 0.5 * (count - 1)) * spacing * tangent);
  return spots;
}

std::vector<Vec2> supporterSpots(const WorldState& state, TeamColor us, const Vec2& ball, int count,
                                 const FieldGeometry& field, const TeamSide& side) {
  std::vector<Vec2> spots;
  if (count <= 0) return spots;
  const double x_far = 0.5 * field.length - field.defense_depth - 0.4;
  struct Candidate {
    Vec2 p;
    double score;
  };
  std::vector<Candidate> candidates;
  for (double ahead : {1.5, 2.5, 3.5}) {
    for (double y_share : {-0.33, 0.0, 0.33}) {
      const double x = side.attack_sign * std::min(side.attack_sign * ball.x() + ahead, x_far);
      const Vec2 p(x, y_share * field.width);
      double opp = kClearanceCap_m;
      for (const RobotState& r : state.robots)
        if (r.team != us) opp = std::min(opp, (r.pos - p).norm());
      const double line = std::min(lineClearance(state, us, ball, p), kClearanceCap_m);
      const double score = opp + line + 0.2 * side.attack_sign * p.x() - 0.3 * std::abs(y_share);
      candidates.push_back({p, score});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score > b.score : (a.p.y() != b.p.y() ? a.p.y() < b.p.y() : a.p.x() < b.p.x());
  });
  for (const Candidate& c : candidates) {
    if (int(spots.size()) == count) break;
    bool near = false;
    for (const Vec2& s : spots) near = near || (s - c.p).norm() < 1.3;
    if (!near) spots.push_back(c.p);
  }
  while (int(spots.size()) < count) spots.push_back(candidates[spots.size() % candidates.size()].p);
  return spots;
}

Vec2 kickoffSpot(const Vec2& target, const FieldGeometry& field, const TeamSide& side, double margin) {
  Vec2 t = target;
  const double own_x = -(field.robot_radius + margin);  // along the attack direction
  if (side.attack_sign * t.x() > own_x) t.x() = side.attack_sign * own_x;
  const double r = field.center_circle_radius + field.robot_radius + margin;
  if (t.norm() < r) {
    const Vec2 dir = t.norm() > 1e-6 ? Vec2(t.normalized()) : Vec2(-side.attack_sign, 0);
    t = r * dir;
    if (side.attack_sign * t.x() > own_x) t = Vec2(side.attack_sign * own_x, std::copysign(r, t.y() == 0 ? 1.0 : t.y()));
  }
  return t;
}

}  // namespace ssl
