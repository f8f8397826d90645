#include "model/robot_motion_2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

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
  // The α range in which each axis's limit covers its components of the start and the target
  // velocity: then no axis starts over its split speed limit, whose brake would leave the circle
  // |v| ≤ v_max while the other axis speeds up. Where no α covers both (start and target point
  // different ways, both fast), only the target's components are covered and an axis may brake.
  auto alphaRange = [&](double vx, double vy) {
    return std::pair{std::asin(std::min(1.0, vy / robot.v_max)), std::acos(std::min(1.0, vx / robot.v_max))};
  };
  auto [lo, hi] = alphaRange(std::max(std::abs(v_target_F.x()), std::abs(v0_F.x())),
                             std::max(std::abs(v_target_F.y()), std::abs(v0_F.y())));
  if (lo > hi) {
    std::tie(lo, hi) = alphaRange(std::abs(v_target_F.x()), std::abs(v_target_F.y()));
  }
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
  if (!out.synchronized && std::isfinite(out.time)) {
    // No α lets the axes meet (α is pinned at an end of its range, or an axis's time jumps).
    // Stretch the early axis instead: within its split limits, arrive at exactly the slower time.
    // Where the early axis cannot take that long either (its feasible arrival times have a gap:
    // moving fast, close to its target, it must turn and come back), find the first later time at
    // which both axes fit, and stretch both to it.
    const double c = std::max(0.0, std::cos(best_alpha));
    const double s = std::max(0.0, std::sin(best_alpha));
    auto fitAxes = [&](double duration, Profile1D& x, Profile1D& y) {
      x = best.x.time == duration ? best.x
                                  : planMotion1DTimed(p0_F.x(), v0_F.x(), p_target_F.x(), v_target_F.x(),
                                                      {robot.v_max * c, robot.a_max * c}, duration);
      y = best.y.time == duration ? best.y
                                  : planMotion1DTimed(p0_F.y(), v0_F.y(), p_target_F.y(), v_target_F.y(),
                                                      {robot.v_max * s, robot.a_max * s}, duration);
      return std::isfinite(x.time) && std::isfinite(y.time);
    };
    Profile1D x, y;
    double t_fit = out.time;
    if (!fitAxes(t_fit, x, y)) {
      // Exponential search for a time that fits, then bisection for the first one.
      double t_bad = out.time, t_good = out.time;
      double delta = 0.05;
      bool found = false;
      for (int step = 0; step < 20 && !found; ++step, delta *= 2) {
        t_good = out.time + delta;
        found = fitAxes(t_good, x, y);
        if (!found) t_bad = t_good;
      }
      if (found) {
        for (int step = 0; step < kMaxBisectionSteps && t_good - t_bad > kSyncTolerance_s; ++step) {
          const double mid = 0.5 * (t_bad + t_good);
          if (fitAxes(mid, x, y)) {
            t_good = mid;
          } else {
            t_bad = mid;
          }
        }
        t_fit = t_good;
      } else {
        t_fit = -1;
      }
    }
    if (t_fit > 0 && fitAxes(t_fit, x, y)) {
      out.x = x;
      out.y = y;
      out.time = t_fit;
      out.synchronized = std::abs(x.time - y.time) <= kSyncTolerance_s;
    }
  }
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
