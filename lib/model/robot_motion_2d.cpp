#include "model/robot_motion_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/angles.hpp"
#include "core/error.hpp"

namespace ssl {
namespace {

// Bisection on α stops when the bracket is this narrow [rad] (well below what changes a time by
// kSyncTolerance_s at SSL speeds) or when the axes' times agree within kSyncTolerance_s.
constexpr double kAlphaTolerance_rad = 1e-10;
constexpr int kMaxBisectionSteps = 64;

struct AxisPair {
  Profile1D x;
  Profile1D y;
  double slower() const { return std::max(x.time, y.time); }
};

AxisPair planAxes(double alpha, const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                  const RobotParams& robot) {
  // Clamp the tiny negative cosines of α = π/2 in floating point.
  const double c = std::max(0.0, std::cos(alpha));
  const double s = std::max(0.0, std::sin(alpha));
  return {planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), {robot.v_max * c, robot.a_max * c}),
          planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), {robot.v_max * s, robot.a_max * s})};
}

}  // namespace

Profile2D planMotion2D(const Vec2& p0_F, const Vec2& v0_F, const Vec2& p_target_F, const Vec2& v_target_F,
                       const RobotParams& robot) {
  SSL_DEMAND(p0_F.allFinite() && v0_F.allFinite() && p_target_F.allFinite() && v_target_F.allFinite());
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  Profile2D out;
  if (v_target_F.norm() > robot.v_max) {
    out.reachable = false;
    out.synchronized = false;
    out.time = std::numeric_limits<double>::infinity();
    return out;
  }
  // The α range in which each axis can still reach its target velocity component.
  double lo = std::asin(std::min(1.0, std::abs(v_target_F.y()) / robot.v_max));
  double hi = std::acos(std::min(1.0, std::abs(v_target_F.x()) / robot.v_max));
  if (lo > hi) {  // |v_target| = v_max up to rounding: one α only
    lo = hi = 0.5 * (lo + hi);
  }

  // Tx(α) never decreases with α (x's limits shrink), Ty(α) never increases: bisect on Tx − Ty.
  AxisPair best = planAxes(lo, p0_F, v0_F, p_target_F, v_target_F, robot);
  double best_alpha = lo;
  auto consider = [&](double alpha, const AxisPair& axes) {
    if (axes.slower() < best.slower()) {
      best = axes;
      best_alpha = alpha;
    }
  };
  const AxisPair at_hi = planAxes(hi, p0_F, v0_F, p_target_F, v_target_F, robot);
  consider(hi, at_hi);
  for (int step = 0; step < kMaxBisectionSteps && hi - lo > kAlphaTolerance_rad; ++step) {
    const double mid = 0.5 * (lo + hi);
    const AxisPair axes = planAxes(mid, p0_F, v0_F, p_target_F, v_target_F, robot);
    consider(mid, axes);
    if (std::abs(axes.x.time - axes.y.time) <= kSyncTolerance_s) break;
    if (axes.x.time > axes.y.time) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  out.x = best.x;
  out.y = best.y;
  out.alpha = best_alpha;
  out.time = best.slower();
  out.synchronized = std::abs(best.x.time - best.y.time) <= kSyncTolerance_s;
  return out;
}

double predictRobotArrivalTime(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                               const Vec2& v_target_F, const RobotParams& robot) {
  return planMotion2D(p_robot_F, v_robot_F, p_target_F, v_target_F, robot).time;
}

Vec2 positionAt(const Profile2D& profile, double t) { return {positionAt(profile.x, t), positionAt(profile.y, t)}; }
Vec2 velocityAt(const Profile2D& profile, double t) { return {velocityAt(profile.x, t), velocityAt(profile.y, t)}; }
Vec2 accelerationAt(const Profile2D& profile, double t) {
  return {accelerationAt(profile.x, t), accelerationAt(profile.y, t)};
}

}  // namespace ssl
