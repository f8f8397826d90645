#include "ssltool/strategy/motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/angles.hpp"

namespace ssl {
namespace {

/// A target this close counts as reached: no velocity [m].
constexpr double kArrived_m = 0.01;
/// The field's lines less this keep targets on the carpet we may use [m].
constexpr double kFieldInset_m = 0.05;
/// Robots keep clear of where the ball rolls within this [s].
constexpr double kFleeHorizon_s = 0.6;

Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

/// The defence area of the goal at x = sign × L/2 grown by `grow`: x from the inner edge to the
/// goal line, |y| ≤ half width.
struct AreaBox {
  double x_inner, x_line, half_width;
};

AreaBox areaBox(const FieldGeometry& field, double goal_sign, double grow) {
  return {goal_sign * (0.5 * field.length - field.defense_depth - grow), goal_sign * 0.5 * field.length,
          0.5 * field.defense_width + grow};
}

bool inBox(const Vec2& p, const AreaBox& b) {
  const double s = b.x_line > 0 ? 1.0 : -1.0;  // the goal's side; the box runs on beyond its line
  return s * p.x() >= s * b.x_inner && std::abs(p.y()) <= b.half_width;
}

/// `p` out of box `b` to the nearest of its inner edge and its sides.
Vec2 outOfBox(const Vec2& p, const AreaBox& b) {
  const double to_inner = std::abs(p.x() - b.x_inner);
  const double to_side = b.half_width - std::abs(p.y());
  if (to_inner <= to_side) return {b.x_inner, p.y()};
  return {p.x(), std::copysign(b.half_width, p.y() == 0 ? 1.0 : p.y())};
}

/// A target pushed onto the ball's rim lies this far outside it [m], found among this many points of it.
constexpr double kRimMargin_m = 0.02;
constexpr int kRimSamples = 32;

}  // namespace

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

double lineClearance(const WorldState& state, TeamColor us, const Vec2& a, const Vec2& b) {
  double clearance = std::numeric_limits<double>::infinity();
  for (const RobotState& r : state.robots)
    if (r.team != us) clearance = std::min(clearance, distanceToSegment(r.pos, a, b));
  return clearance;
}

bool inDefenseArea(const Vec2& p, const FieldGeometry& field, const TeamSide& side, bool own, double grow) {
  const double sign = own ? -side.attack_sign : side.attack_sign;
  return inBox(p, areaBox(field, sign, grow));
}

std::vector<Obstacle> obstaclesFor(const WorldState& state, const RobotState& self, const MotionLimits& limits) {
  std::vector<Obstacle> obstacles;
  for (const RobotState& r : state.robots) {
    if (r.team == self.team && r.id == self.id) continue;
    obstacles.push_back({r.pos, limits.robot_clearance});
  }
  if (limits.ball_clearance > 0 && state.ball) obstacles.push_back({state.ball->pos, limits.ball_clearance});
  return obstacles;
}

Vec2 legalTarget(const Vec2& target, const FieldGeometry& field, const TeamSide& side, const MotionLimits& limits,
                 const std::optional<BallState>& ball, double defense_margin) {
  Vec2 t = target;
  const double grow = field.robot_radius + defense_margin;
  if (limits.ball_clearance > 0 && ball) {
    const Vec2 d = t - ball->pos;
    if (d.norm() < limits.ball_clearance) {
      const Vec2 dir = d.norm() > 1e-6 ? Vec2(d.normalized()) : Vec2(-side.attack_sign, 0);
      t = ball->pos + limits.ball_clearance * dir;
    }
  }
  if (limits.avoid_defense_area && inBox(t, areaBox(field, -side.attack_sign, grow)))
    t = outOfBox(t, areaBox(field, -side.attack_sign, grow));
  if (limits.avoid_opponent_area && inBox(t, areaBox(field, side.attack_sign, grow)))
    t = outOfBox(t, areaBox(field, side.attack_sign, grow));
  const double hx = 0.5 * field.length - kFieldInset_m, hy = 0.5 * field.width - kFieldInset_m;
  const Vec2 clamped(std::clamp(t.x(), -hx, hx), std::clamp(t.y(), -hy, hy));
  if (limits.ball_clearance > 0 && ball && (clamped - ball->pos).norm() < limits.ball_clearance) {
    // The field's edge took the target back into the ball's disc (a ball near a corner or a line):
    // the point of the disc's rim inside the field (and outside our area where asked) nearest the target.
    Vec2 best = clamped;
    double best_d = std::numeric_limits<double>::infinity();
    const double rim = limits.ball_clearance + kRimMargin_m;
    for (int k = 0; k < kRimSamples; ++k) {
      const double a = 2 * kPi * k / kRimSamples;
      const Vec2 p = ball->pos + rim * Vec2(std::cos(a), std::sin(a));
      if (std::abs(p.x()) > hx || std::abs(p.y()) > hy) continue;
      if (limits.avoid_defense_area && inBox(p, areaBox(field, -side.attack_sign, grow))) continue;
      const double d = (p - target).norm();
      if (d < best_d) {
        best_d = d;
        best = p;
      }
    }
    return best;
  }
  return clamped;
}

Vec2 crashSafeVelocity(const WorldState& state, const RobotState& self, const Vec2& v_F) {
  Vec2 v = v_F;
  for (const RobotState& r : state.robots) {
    if (r.team == self.team) continue;
    const Vec2 rel = r.pos - self.pos;
    const double d = rel.norm();
    if (d > kCrashGuardDistance_m || d < 1e-9) continue;
    const Vec2 n = rel / d;
    const double closing = (v - r.vel).dot(n);
    if (closing > kCrashClosingSpeed_mps) v -= (closing - kCrashClosingSpeed_mps) * n;
  }
  return v;
}

RobotOrder moveTo(const WorldState& state, const RobotState& self, const Vec2& target_in, double heading,
                  const FieldGeometry& field, const TeamSide& side, const RobotParams& robot,
                  const StrategyParams& params, const MotionLimits& limits) {
  RobotOrder order;
  order.id = self.id;
  const Vec2 target = legalTarget(target_in, field, side, limits, state.ball, params.defense_margin);
  Vec2 to = target - self.pos;
  const double distance = to.norm();
  Vec2 v = Vec2::Zero();
  if (distance > kArrived_m) {
    Vec2 dir = to / distance;
    // The nearest disc that the straight line enters before the target: pass it on its nearer tangent.
    double nearest = std::numeric_limits<double>::infinity();
    for (const Obstacle& o : obstaclesFor(state, self, limits)) {
      const Vec2 rel = o.centre - self.pos;
      const double along = rel.dot(dir);
      if (along <= 0 || along > distance + o.radius) continue;
      const double across = rel.dot(perp(dir));
      if (std::abs(across) >= o.radius || along >= nearest) continue;
      if ((target - o.centre).norm() < o.radius) continue;  // the target itself is at the disc: go
      nearest = along;
      const double d = rel.norm();
      if (d <= o.radius) {
        dir = Vec2(-rel.normalized());  // inside the disc: straight out
      } else {
        const double tangent = std::asin(std::min(1.0, o.radius / d));
        const double base = std::atan2(rel.y(), rel.x());
        const double side_sign = across > 0 ? -1.0 : 1.0;  // to the side the target lies off the centre
        const double a = base + side_sign * tangent;
        dir = Vec2(std::cos(a), std::sin(a));
      }
    }
    // Our defence area between us and the target (not the goalie's): slide along its edge.
    const double grow = field.robot_radius + params.defense_margin;
    const AreaBox own = areaBox(field, -side.attack_sign, grow);
    if (limits.avoid_defense_area && inBox(self.pos, own)) {
      dir = (outOfBox(self.pos, own) - self.pos).normalized();
    } else if (limits.avoid_defense_area && inBox(self.pos + 0.3 * dir, own)) {
      // moving into it: keep the component along the edge
      const Vec2 out = outOfBox(self.pos + 0.3 * dir, own) - (self.pos + 0.3 * dir);
      const Vec2 n = out.norm() > 1e-9 ? Vec2(out.normalized()) : Vec2(side.attack_sign, 0);
      Vec2 slide = dir - dir.dot(n) * n;
      dir = slide.norm() > 1e-6 ? Vec2(slide.normalized()) : n;
    }
    const double brake = std::sqrt(2 * kBrakeShare * robot.a_max * distance);
    const double speed = std::min({limits.v_max, params.position_gain * distance, brake});
    v = speed * dir;
  }
  // Away from the ball (where the game asks): off the ball's path of the next kFleeHorizon_s.
  if (limits.ball_clearance > 0 && state.ball) {
    const Vec2 a = state.ball->pos, b = a + kFleeHorizon_s * state.ball->vel;
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0 ? std::clamp((self.pos - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 away = self.pos - (a + u * ab);
    if (away.norm() < limits.ball_clearance) {
      const Vec2 flee = away.norm() > 1e-6 ? Vec2(away.normalized())
                        : len2 > 0          ? Vec2(perp(ab).normalized())
                                            : Vec2(-side.attack_sign, 0);
      v = limits.v_max * flee;
    }
  }
  order.v_F = v;
  order.omega = std::clamp(params.heading_gain * wrapAngle(heading - self.orientation), -params.max_omega,
                           params.max_omega);
  return order;
}

}  // namespace ssl
