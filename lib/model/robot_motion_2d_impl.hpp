// The definitions of robot_motion_2d.hpp's SSL_HD functions: the one source of the 2D robot motion
// for the host and the CUDA device. Included by model/robot_motion_2d.hpp; include that header, not
// this one.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.hpp"
#include "model/robot_motion_2d.hpp"

namespace ssl {
namespace detail::motion_2d {

// The search on α stops when the bracket is this narrow [rad] (well below what changes a time by
// kSyncTolerance_s at SSL speeds) or when the axes' times agree within kSyncTolerance_s.
inline constexpr double kAlphaTolerance_rad = 1e-10;
inline constexpr int kMaxBisectionSteps = 64;
// Splits sampled to find those that keep |v| ≤ v_max when the split found does not.
inline constexpr int kScanSplits = 32;

// The two axes' time-optimal times for a split angle α (no segments built).
struct AxisTimes {
  double x = 0;
  double y = 0;
  SSL_HD double slower() const { return std::max(x, y); }
};

SSL_HD inline AxisTimes axisTimes(double alpha, const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                                  const RobotParams& robot) {
  // Clamp the tiny negative cosines of α = π/2 in floating point.
  const double c = std::max(0.0, std::cos(alpha));
  const double s = std::max(0.0, std::sin(alpha));
  return {motionTime1D(p0.x(), v0.x(), pt.x(), vt.x(), {robot.v_max * c, robot.a_max * c}),
          motionTime1D(p0.y(), v0.y(), pt.y(), vt.y(), {robot.v_max * s, robot.a_max * s})};
}

// Whether the split α keeps the combined speed within v_max (+1e-9) until the slower axis arrives.
// Both axes are piecewise linear in v, so |v|² is convex between segment ends: checking those is
// exact. A split where no axis starts over its speed limit always passes (checked first, cheaply).
SSL_HD inline bool keepsSpeedLimit(double alpha, const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                                   const RobotParams& robot) {
  const double c = std::max(0.0, std::cos(alpha));
  const double s = std::max(0.0, std::sin(alpha));
  if (std::abs(v0.x()) <= robot.v_max * c && std::abs(v0.y()) <= robot.v_max * s) return true;
  const Profile1D x = planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), {robot.v_max * c, robot.a_max * c});
  const Profile1D y = planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), {robot.v_max * s, robot.a_max * s});
  const double t_end = std::max(x.time, y.time);
  if (!std::isfinite(t_end)) return false;
  auto within = [&](double t) { return std::hypot(velocityAt(x, t), velocityAt(y, t)) <= robot.v_max + 1e-9; };
  if (!within(0.0)) return false;
  for (const Profile1D* axis : {&x, &y}) {
    for (std::size_t k = 0; k < axis->count; ++k) {
      const double end = axis->segments[k].t_start + axis->segments[k].duration;
      if (end <= t_end && !within(end * (1 - 1e-15))) return false;  // the left limit at the end
    }
  }
  return true;
}

struct AlphaSearch {
  bool reachable = true;
  double alpha = 0;
  AxisTimes times;
};

// The split angle whose axes' times are closest to equal (or, without a crossing, the end where
// the slower axis is fastest).
SSL_HD inline AlphaSearch searchAlpha(const Vec2& p0_F, const Vec2& v0_F, const Vec2& p_target_F,
                                      const Vec2& v_target_F, const RobotParams& robot) {
  AlphaSearch result;

  SSL_DEMAND(allFinite(p0_F) && allFinite(v0_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  if (v_target_F.norm() > robot.v_max) {
    result.reachable = false;
    result.times = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    return result;
  }
  // The α range in which each axis can still reach its component of the target velocity.
  auto alphaRange = [&](double vx, double vy) {
    return std::pair{std::asin(std::min(1.0, vy / robot.v_max)), std::acos(std::min(1.0, vx / robot.v_max))};
  };
  auto [lo, hi] = alphaRange(std::abs(v_target_F.x()), std::abs(v_target_F.y()));
  if (lo > hi) {  // |v_target| = v_max up to rounding: one α only
    lo = hi = 0.5 * (lo + hi);
  }
  const double range_lo = lo, range_hi = hi;

  // Tx(α) never decreases with α (x's limits shrink), Ty(α) never increases: find the root of
  // f(α) = Tx − Ty by regula falsi (Illinois variant), with a bisection step whenever a value is
  // infinite or the bracket fails to shrink by half, so a jump in f is bracketed like a root.
  const Vec2 &p0 = p0_F, &v0 = v0_F, &pt = p_target_F, &vt = v_target_F;
  AxisTimes t_lo = axisTimes(lo, p0, v0, pt, vt, robot);
  AxisTimes t_hi = axisTimes(hi, p0, v0, pt, vt, robot);
  AxisTimes best = t_lo.slower() <= t_hi.slower() ? t_lo : t_hi;
  double best_alpha = t_lo.slower() <= t_hi.slower() ? lo : hi;
  double f_lo = t_lo.x - t_lo.y;
  double f_hi = t_hi.x - t_hi.y;
  if (f_lo < 0 && f_hi > 0) {
    // First guess: the direction of the move, exact for moves from and to rest with the axes'
    // distances in the ratio tan α; it splits the bracket before regula falsi starts.
    const Vec2 d = pt - p0;
    const double guess = std::atan2(std::abs(d.y()), std::abs(d.x()));
    if (guess > lo && guess < hi) {
      const AxisTimes t = axisTimes(guess, p0, v0, pt, vt, robot);
      if (t.slower() < best.slower()) {
        best = t;
        best_alpha = guess;
      }
      const double f = t.x - t.y;
      if (f > 0) {
        hi = guess;
        f_hi = f;
      } else {
        lo = guess;
        f_lo = f;
      }
    }
  }
  if (f_lo < 0 && f_hi > 0 && std::abs(best.x - best.y) > kSyncTolerance_s) {
    int side = 0;
    double width = hi - lo;
    for (int step = 0; step < kMaxBisectionSteps && hi - lo > kAlphaTolerance_rad; ++step) {
      const bool finite = std::isfinite(f_lo) && std::isfinite(f_hi);
      double mid = finite ? (lo * f_hi - hi * f_lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi) || (step % 4 == 3 && hi - lo > 0.5 * width)) mid = 0.5 * (lo + hi);
      if (step % 4 == 3) width = hi - lo;
      const AxisTimes t = axisTimes(mid, p0, v0, pt, vt, robot);
      if (t.slower() < best.slower()) {
        best = t;
        best_alpha = mid;
      }
      const double f = t.x - t.y;
      if (std::abs(f) <= kSyncTolerance_s) break;
      if (f > 0) {
        hi = mid;
        f_hi = f;
        if (side == 1) f_lo *= 0.5;
        side = 1;
      } else {
        lo = mid;
        f_lo = f;
        if (side == -1) f_hi *= 0.5;
        side = -1;
      }
    }
  }
  result.alpha = best_alpha;
  result.times = best;

  // An axis that starts faster than its split speed limit brakes at its split a_max while the other
  // axis may speed up, which can leave the circle |v| ≤ v_max although the start is inside it. If
  // the split found does, take instead the first split that stays inside on the way from it to the
  // α range where no axis starts over its limit (that range covers the start's and the target's
  // components and always stays inside; the slower axis only gets slower further on). Where that
  // range is empty (start and target velocity point different ways, both fast), take the fastest
  // inside split among kScanSplits evenly spaced α and the edges of the inside stretches between
  // them (found by bisection).
  if (v0_F.norm() <= robot.v_max && !keepsSpeedLimit(best_alpha, p0, v0, pt, vt, robot)) {
    bool found_inside = false;
    auto consider = [&](double alpha) {
      const AxisTimes t = axisTimes(alpha, p0, v0, pt, vt, robot);
      if (!found_inside || t.slower() < result.times.slower()) {
        result.alpha = alpha;
        result.times = t;
        found_inside = true;
      }
    };
    // The first α from `outside` towards `inside` (which stays inside) that stays inside.
    auto edge = [&](double outside, double inside) {
      for (int step = 0; step < kMaxBisectionSteps && std::abs(inside - outside) > kAlphaTolerance_rad; ++step) {
        const double mid = 0.5 * (inside + outside);
        (keepsSpeedLimit(mid, p0, v0, pt, vt, robot) ? inside : outside) = mid;
      }
      return inside;
    };
    auto [safe_lo, safe_hi] = alphaRange(std::max(std::abs(v_target_F.x()), std::abs(v0_F.x())),
                                         std::max(std::abs(v_target_F.y()), std::abs(v0_F.y())));
    safe_lo = std::max(safe_lo, range_lo);
    safe_hi = std::min(safe_hi, range_hi);
    if (safe_lo <= safe_hi) {
      consider(edge(best_alpha, best_alpha < safe_lo ? safe_lo : safe_hi));
    } else {
      double prev_alpha = range_lo;
      bool prev_inside = keepsSpeedLimit(range_lo, p0, v0, pt, vt, robot);
      if (prev_inside) consider(range_lo);
      for (int i = 1; i <= kScanSplits; ++i) {
        const double alpha = range_lo + (range_hi - range_lo) * i / kScanSplits;
        const bool inside = keepsSpeedLimit(alpha, p0, v0, pt, vt, robot);
        if (inside) consider(alpha);
        if (inside != prev_inside) consider(inside ? edge(prev_alpha, alpha) : edge(alpha, prev_alpha));
        prev_alpha = alpha;
        prev_inside = inside;
      }
    }
  }
  return result;
}

// The profiles for the split that searchAlpha found, the early axis stretched where needed.
SSL_HD inline Profile2D buildProfile(const AlphaSearch& found, const Vec2& p0_F, const Vec2& v0_F,
                                     const Vec2& p_target_F, const Vec2& v_target_F, const RobotParams& robot) {
  Profile2D out;
  if (!found.reachable) {
    out.reachable = false;
    out.synchronized = false;
    out.time = std::numeric_limits<double>::infinity();
    return out;
  }
  const Vec2 &p0 = p0_F, &v0 = v0_F, &pt = p_target_F, &vt = v_target_F;
  const double best_alpha = found.alpha;
  const AxisTimes best = found.times;
  const double c_best = std::max(0.0, std::cos(best_alpha));
  const double s_best = std::max(0.0, std::sin(best_alpha));
  out.x = planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), {robot.v_max * c_best, robot.a_max * c_best});
  out.y = planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), {robot.v_max * s_best, robot.a_max * s_best});
  out.alpha = best_alpha;
  out.time = best.slower();
  out.synchronized = std::abs(best.x - best.y) <= kSyncTolerance_s;
  if (!out.synchronized && std::isfinite(out.time)) {
    // No α lets the axes meet (α is pinned at an end of its range, or an axis's time jumps).
    // Stretch the early axis instead: within its split limits, arrive at exactly the slower time.
    // Where the early axis cannot take that long either (its feasible arrival times have a gap:
    // moving fast, close to its target, it must turn and come back), find the first later time at
    // which both axes fit, and stretch both to it.
    const double c = std::max(0.0, std::cos(best_alpha));
    const double s = std::max(0.0, std::sin(best_alpha));
    const Profile1D best_x = out.x, best_y = out.y;
    auto fitAxes = [&](double duration, Profile1D& x, Profile1D& y) {
      x = best_x.time == duration ? best_x
                                  : planMotion1DTimed(p0_F.x(), v0_F.x(), p_target_F.x(), v_target_F.x(),
                                                      {robot.v_max * c, robot.a_max * c}, duration);
      y = best_y.time == duration ? best_y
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
      bool fits = false;
      for (int step = 0; step < 20 && !fits; ++step, delta *= 2) {
        t_good = out.time + delta;
        fits = fitAxes(t_good, x, y);
        if (!fits) t_bad = t_good;
      }
      if (fits) {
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

}  // namespace detail::motion_2d

SSL_HD inline Profile2D planMotion2D(const Vec2& p0_F, const Vec2& v0_F, const Vec2& p_target_F, const Vec2& v_target_F,
                                     const RobotParams& robot) {
  using namespace detail::motion_2d;
  SSL_DEMAND(allFinite(p0_F) && allFinite(v0_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  return buildProfile(searchAlpha(p0_F, v0_F, p_target_F, v_target_F, robot), p0_F, v0_F, p_target_F, v_target_F,
                      robot);
}

SSL_HD inline double predictRobotArrivalTime(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                             const Vec2& v_target_F, const RobotParams& robot) {
  using namespace detail::motion_2d;
  SSL_DEMAND(allFinite(p_robot_F) && allFinite(v_robot_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  // Times only; the profiles are built (and the early axis stretched) only when the axes do not
  // meet, where the stretching may move the arrival time.
  const AlphaSearch found = searchAlpha(p_robot_F, v_robot_F, p_target_F, v_target_F, robot);
  if (!found.reachable) return std::numeric_limits<double>::infinity();
  if (std::abs(found.times.x - found.times.y) <= kSyncTolerance_s) return found.times.slower();
  return buildProfile(found, p_robot_F, v_robot_F, p_target_F, v_target_F, robot).time;
}

SSL_HD inline double robotArrivalTimeLowerBound(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                                const Vec2& v_target_F, const RobotParams& robot) {
  // Each axis alone with the full limits: a split profile stays within them, so it is no faster.
  const MotionLimits1D full{robot.v_max, robot.a_max};
  return std::max(motionTime1D(p_robot_F.x(), v_robot_F.x(), p_target_F.x(), v_target_F.x(), full),
                  motionTime1D(p_robot_F.y(), v_robot_F.y(), p_target_F.y(), v_target_F.y(), full));
}

}  // namespace ssl
