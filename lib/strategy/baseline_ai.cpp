#include "ssltool/strategy/baseline_ai.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/angles.hpp"

namespace ssl {
namespace {

Vec2 clampNorm(const Vec2& v, double limit) {
  const double n = v.norm();
  return n > limit ? Vec2(v * (limit / n)) : v;
}

class IdleAi final : public TeamAi {
 public:
  explicit IdleAi(const TeamSide& side) : side_(side) {}
  std::string_view name() const override { return "idle"; }
  std::vector<RobotOrder> decide(const WorldState&) override { return {}; }

 private:
  TeamSide side_;
};

class ChaserAi final : public TeamAi {
 public:
  ChaserAi(const TeamSide& side, const FieldGeometry& field, const RobotParams& robot, const ChaserTuning& tuning)
      : side_(side), field_(field), robot_(robot), tuning_(tuning) {}
  std::string_view name() const override { return "chaser"; }

  /// The point of the goal mouth to shoot at: of its centre and two points towards the posts, the one
  /// whose line from the ball passes farthest from the opponents.
  Vec2 aimPoint(const WorldState& state, const Vec2& ball) const {
    const Vec2 centre = side_.opponentGoal(field_);
    Vec2 best = centre;
    double best_clearance = -1;
    for (double share : {0.0, -kAimShare, kAimShare}) {
      const Vec2 aim = centre + Vec2(0, share * field_.goal_width);
      double clearance = std::numeric_limits<double>::infinity();
      for (const RobotState& r : state.robots) {
        if (r.team == side_.us) continue;
        clearance = std::min(clearance, distanceToSegment(r.pos, ball, aim));
      }
      if (clearance > best_clearance + 1e-9) {
        best_clearance = clearance;
        best = aim;
      }
    }
    return best;
  }

  static double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + s * ab)).norm();
  }

  /// The aim points towards the posts: this share of the goal's width off its centre.
  static constexpr double kAimShare = 0.35;

  std::vector<RobotOrder> decide(const WorldState& state) override {
    std::vector<RobotOrder> orders;
    if (!state.ball) return orders;
    const Vec2 ball = state.ball->pos;
    // The referee's stoppages bind even a baseline: in HALT it stands (no orders), in STOP and ball
    // placement it backs off to tuning_.stop_distance_m from the ball at tuning_.stop_speed_mps.
    const std::string_view command = state.referee ? std::string_view(state.referee->command) : std::string_view();
    if (command == "HALT" || command.starts_with("TIMEOUT")) return orders;
    if (command == "STOP" || command.starts_with("BALL_PLACEMENT")) {
      for (const RobotState& r : state.robots) {
        if (r.team != side_.us) continue;
        RobotOrder o;
        o.id = r.id;
        const Vec2 away = r.pos - ball;
        if (away.norm() < tuning_.stop_distance_m) {
          o.v_F = tuning_.stop_speed_mps * (away.norm() > 0 ? Vec2(away.normalized()) : Vec2(-side_.attack_sign, 0));
        }
        orders.push_back(o);
      }
      return orders;
    }
    const Vec2 goal = aimPoint(state, ball);
    const Vec2 to_goal = goal - ball;
    const Vec2 dir = to_goal.norm() > 0 ? Vec2(to_goal.normalized()) : Vec2(side_.attack_sign, 0);
    const Vec2 behind = ball - tuning_.behind_ball_m * dir;
    for (const RobotState& r : state.robots) {
      if (r.team != side_.us) continue;
      RobotOrder o;
      o.id = r.id;
      const Vec2 from_ball = r.pos - ball;
      const double along = from_ball.dot(dir);                  // > 0: in front of the ball
      const double across = from_ball.dot(Vec2(-dir.y(), dir.x()));  // off the line through it
      Vec2 v;
      if (along < 0 && std::abs(across) < tuning_.aligned_m) {
        // Behind the ball on the line: push through it towards the goal, the kick armed.
        v = tuning_.push_speed_mps * dir + tuning_.position_gain * (-across) * Vec2(-dir.y(), dir.x());
        o.kick_speed = tuning_.kick_speed_mps;
      } else if (along > -0.5 * tuning_.behind_ball_m) {
        // In front of the ball or beside it: round it, to the side it is on, at a safe distance.
        const Vec2 side_dir = across >= 0 ? Vec2(-dir.y(), dir.x()) : Vec2(dir.y(), -dir.x());
        const Vec2 waypoint = ball + 2 * field_.robot_radius * side_dir - tuning_.behind_ball_m * dir;
        v = tuning_.position_gain * (waypoint - r.pos);
      } else {
        v = tuning_.position_gain * (behind - r.pos);
      }
      o.v_F = clampNorm(v, robot_.v_max);
      const double heading = std::atan2(dir.y(), dir.x());
      o.omega = std::clamp(tuning_.heading_gain * wrapAngle(heading - r.orientation), -tuning_.max_omega_radps,
                           tuning_.max_omega_radps);
      orders.push_back(o);
    }
    return orders;
  }

 private:
  TeamSide side_;
  FieldGeometry field_;
  RobotParams robot_;
  ChaserTuning tuning_;
};

}  // namespace

std::unique_ptr<TeamAi> makeIdleAi(const TeamSide& side) { return std::make_unique<IdleAi>(side); }

std::unique_ptr<TeamAi> makeChaserAi(const TeamSide& side, const FieldGeometry& field, const RobotParams& robot,
                                     const ChaserTuning& tuning) {
  return std::make_unique<ChaserAi>(side, field, robot, tuning);
}

}  // namespace ssl
