// A frozen copy of the 2D robot motion as it was before issue #16 made it fast (commit 5031742,
// lib/model/robot_motion_2d_impl.hpp): the oracle of tests/model/robot_motion_2d_speed_test.cpp,
// which compares 1,000,000 seeded queries of today's implementation with it. Test code only, never
// changed: the library's own source is lib/model/robot_motion_2d_impl.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/error.hpp"
#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl::reference_2d {
namespace detail {

// The split is searched in u = tan(α/2) ∈ [0, 1], which gives cos α = (1 − u²)/(1 + u²) and
// sin α = 2u/(1 + u²) without trigonometry (the search evaluates many splits), and α = 2·atan(u)
// once at the end. The search stops when the bracket in u is this narrow (α changes by at most
// twice as much; well below what changes a time by kSyncTolerance_s at SSL speeds) or when the
// axes' times agree within kSyncTolerance_s.
inline constexpr double kSplitTolerance = 1e-10;
inline constexpr int kMaxBisectionSteps = 64;
// Splits sampled where the bisection's split cannot be used as it is.
inline constexpr int kScanSplits = 32;
// Golden-section steps that narrow the best sampled split where the axes cannot meet: the
// bracket, two sample spacings wide, shrinks to 0.618^20 ≈ 1e-4 of that.
inline constexpr int kGoldenSteps = 20;

// The shares of the limits of split u = tan(α/2): x gets cos α, y gets sin α.
struct SplitShares {
  double x = 1;
  double y = 0;
};

inline SplitShares splitShares(double u) {
  const double w = 1.0 / (1.0 + u * u);
  return {std::max(0.0, (1.0 - u * u) * w), std::max(0.0, 2.0 * u * w)};
}

// One axis's limits under its share of the robot's.
inline MotionLimits1D shareLimits(const RobotParams& robot, double share) {
  return {robot.v_max * share, robot.a_max * share};
}

// tan(α/2) of the angle with sin α = `sine`, cos α = `cosine` (both ≥ 0, not both 0).
inline double halfTangent(double sine, double cosine) { return sine / (1.0 + cosine); }

// The two axes' time-optimal times for a split (no segments built).
struct AxisTimes {
  double x = 0;
  double y = 0;
  double slower() const { return std::max(x, y); }
};

inline AxisTimes axisTimes(double u, const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                                  const RobotParams& robot) {
  const SplitShares k = splitShares(u);
  return {motionTime1D(p0.x(), v0.x(), pt.x(), vt.x(), shareLimits(robot, k.x)),
          motionTime1D(p0.y(), v0.y(), pt.y(), vt.y(), shareLimits(robot, k.y))};
}

// Whether split u keeps the combined speed within v_max (+1e-9) until the slower axis arrives.
// Both axes are piecewise linear in v, so |v|² is convex between segment ends: checking those is
// exact. A split where no axis starts over its speed limit always passes (checked first, cheaply).
inline bool keepsSpeedLimit(double u, const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                                   const RobotParams& robot) {
  const SplitShares k = splitShares(u);
  if (std::abs(v0.x()) <= robot.v_max * k.x && std::abs(v0.y()) <= robot.v_max * k.y) return true;
  const Profile1D x = planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), shareLimits(robot, k.x));
  const Profile1D y = planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), shareLimits(robot, k.y));
  const double t_end = std::max(x.time, y.time);
  if (!std::isfinite(t_end)) return false;
  auto within = [&](double t) { return std::hypot(velocityAt(x, t), velocityAt(y, t)) <= robot.v_max + 1e-9; };
  if (!within(0.0)) return false;
  for (const Profile1D* axis : {&x, &y}) {
    for (std::size_t i = 0; i < axis->count; ++i) {
      const double end = axis->segments[i].t_start + axis->segments[i].duration;
      if (end <= t_end && !within(end * (1 - 1e-15))) return false;  // the left limit at the end
    }
  }
  return true;
}

struct AlphaSearch {
  bool reachable = true;
  double u = 0;  ///< the split found, tan(α/2)
  AxisTimes times;
  double range_lo = 0, range_hi = 0;  ///< the u range where each axis can reach its target velocity
};

// The first time [s] at which both axes of split u can arrive together, given their time-optimal
// `times` there (∞ when never). An axis fits from its time-optimal time on, except in at most one
// gap where, moving fast close to its target, it must turn and come back (firstTimedArrival1D):
// where the slower time falls in the early axis's gap, step past it, and on until both fit.
inline double commonArrivalTime(double u, const AxisTimes& times, const Vec2& p0, const Vec2& v0,
                                       const Vec2& pt, const Vec2& vt, const RobotParams& robot) {
  const SplitShares k = splitShares(u);
  const MotionLimits1D limits_x = shareLimits(robot, k.x), limits_y = shareLimits(robot, k.y);
  double t_fit = times.slower();
  if (std::abs(times.x - times.y) <= kSyncTolerance_s) return t_fit;  // they meet: nothing to stretch
  for (int round = 0; round < 4 && std::isfinite(t_fit); ++round) {  // one gap an axis: two rounds suffice
    const double tx = times.x == t_fit ? t_fit : firstTimedArrival1D(p0.x(), v0.x(), pt.x(), vt.x(), limits_x, t_fit);
    const double ty = times.y == t_fit ? t_fit : firstTimedArrival1D(p0.y(), v0.y(), pt.y(), vt.y(), limits_y, t_fit);
    const double next = std::max(tx, ty);
    if (!(next > t_fit)) break;
    t_fit = next;
  }
  return t_fit;
}

// The split angle whose axes' times are closest to equal (or, without a crossing, the end where
// the slower axis is fastest).
inline AlphaSearch searchAlpha(const Vec2& p0_F, const Vec2& v0_F, const Vec2& p_target_F,
                                      const Vec2& v_target_F, const RobotParams& robot) {
  AlphaSearch result;

  SSL_DEMAND(allFinite(p0_F) && allFinite(v0_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  if (v_target_F.norm() > robot.v_max) {
    result.reachable = false;
    result.times = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    return result;
  }
  // The split range in which each axis can still reach its component of the target velocity:
  // sin α ≥ |vt_y|/v_max, cos α ≥ |vt_x|/v_max.
  const double sin_lo = std::min(1.0, std::abs(v_target_F.y()) / robot.v_max);
  const double cos_hi = std::min(1.0, std::abs(v_target_F.x()) / robot.v_max);
  // The ends are pulled in by 1e-12, so that rounding in the shares (from u, or from α = 2·atan(u)
  // with cos and sin) never puts a target velocity component over its axis's share of v_max.
  double lo = std::min(1.0, halfTangent(sin_lo, std::sqrt(std::max(0.0, 1.0 - sin_lo * sin_lo))) + 1e-12);
  double hi = std::max(0.0, halfTangent(std::sqrt(std::max(0.0, 1.0 - cos_hi * cos_hi)), cos_hi) - 1e-12);
  if (lo > hi) {  // |v_target| = v_max up to rounding: one split only
    lo = hi = 0.5 * (lo + hi);
  }
  result.range_lo = lo;
  result.range_hi = hi;

  // Tx never decreases with α (x's limits shrink), Ty never increases: find the root of
  // f(u) = Tx − Ty by regula falsi (Illinois variant), with a bisection step whenever a value is
  // infinite or the bracket fails to shrink by half, so a jump in f is bracketed like a root.
  const Vec2 &p0 = p0_F, &v0 = v0_F, &pt = p_target_F, &vt = v_target_F;
  AxisTimes t_lo = axisTimes(lo, p0, v0, pt, vt, robot);
  AxisTimes t_hi = axisTimes(hi, p0, v0, pt, vt, robot);
  AxisTimes best = t_lo.slower() <= t_hi.slower() ? t_lo : t_hi;
  double best_u = t_lo.slower() <= t_hi.slower() ? lo : hi;
  double f_lo = t_lo.x - t_lo.y;
  double f_hi = t_hi.x - t_hi.y;
  if (f_lo < 0 && f_hi > 0) {
    // First guess: the direction of the move, exact for moves from and to rest with the axes'
    // distances in the ratio tan α; it splits the bracket before regula falsi starts.
    const Vec2 d = pt - p0;
    const double distance = d.norm();
    const double guess = distance > 0 ? halfTangent(std::abs(d.y()) / distance, std::abs(d.x()) / distance) : 0.0;
    if (guess > lo && guess < hi) {
      const AxisTimes t = axisTimes(guess, p0, v0, pt, vt, robot);
      if (t.slower() < best.slower()) {
        best = t;
        best_u = guess;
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
    for (int step = 0; step < kMaxBisectionSteps && hi - lo > kSplitTolerance; ++step) {
      const bool finite = std::isfinite(f_lo) && std::isfinite(f_hi);
      double mid = finite ? (lo * f_hi - hi * f_lo) / (f_hi - f_lo) : 0.5 * (lo + hi);
      if (!(mid > lo && mid < hi) || (step % 4 == 3 && hi - lo > 0.5 * width)) mid = 0.5 * (lo + hi);
      if (step % 4 == 3) width = hi - lo;
      const AxisTimes t = axisTimes(mid, p0, v0, pt, vt, robot);
      if (t.slower() < best.slower()) {
        best = t;
        best_u = mid;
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
  result.u = best_u;
  result.times = best;
  return result;
}

// The split to plan with, and the common arrival time of its axes (∞ where none fits).
struct SplitChoice {
  double u = 0;
  AxisTimes times;
  double t_common = 0;
};

// The split searchAlpha found where its axes can arrive together as they are; else the best split
// by common arrival time. Splits that leave |v| ≤ v_max from a start within it do not count.
inline SplitChoice chooseSplit(const AlphaSearch& found, const Vec2& p0, const Vec2& v0, const Vec2& pt,
                                      const Vec2& vt, const RobotParams& robot) {
  const bool check_speed = v0.norm() <= robot.v_max;
  auto commonOf = [&](double u, const AxisTimes& t) {
    if (check_speed && !keepsSpeedLimit(u, p0, v0, pt, vt, robot)) return std::numeric_limits<double>::infinity();
    return commonArrivalTime(u, t, p0, v0, pt, vt, robot);
  };
  SplitChoice best{found.u, found.times, commonOf(found.u, found.times)};
  if (best.t_common <= found.times.slower()) return best;
  // The split found cannot be used as it is: the early axis cannot wait for the slower one
  // without turning back, or the split leaves the circle. Another split, slower in its slower
  // axis, may let both arrive together sooner: take the best of kScanSplits + 1 splits evenly
  // spaced in u, then narrow the best one's neighbourhood by golden-section steps.
  auto consider = [&](double u) {
    const AxisTimes t = axisTimes(u, p0, v0, pt, vt, robot);
    const double common = commonOf(u, t);
    if (common < best.t_common) best = {u, t, common};
    return common;
  };
  const double lo = found.range_lo, hi = found.range_hi;
  const double width = (hi - lo) / kScanSplits;
  for (int i = 0; i <= kScanSplits; ++i) consider(lo + (hi - lo) * i / kScanSplits);
  if (width > 0) {
    // Golden-section search around the best so far: one new split a step, the other kept.
    constexpr double kGolden = 0.6180339887498949;
    double left = std::max(lo, best.u - width), right = std::min(hi, best.u + width);
    double m1 = right - kGolden * (right - left), m2 = left + kGolden * (right - left);
    double c1 = consider(m1), c2 = consider(m2);
    for (int step = 0; step < kGoldenSteps; ++step) {
      if (c1 <= c2) {
        right = m2;
        m2 = m1;
        c2 = c1;
        m1 = right - kGolden * (right - left);
        c1 = consider(m1);
      } else {
        left = m1;
        m1 = m2;
        c1 = c2;
        m2 = left + kGolden * (right - left);
        c2 = consider(m2);
      }
    }
  }
  if (!std::isfinite(best.t_common)) best = {found.u, found.times, best.t_common};  // nothing fits
  return best;
}

// The profiles for the chosen split, the axes stretched to their common arrival time where needed.
inline Profile2D buildProfile(const SplitChoice& choice, const Vec2& p0, const Vec2& v0, const Vec2& pt,
                                     const Vec2& vt, const RobotParams& robot) {
  Profile2D out;
  const double u = choice.u;
  const AxisTimes& times = choice.times;
  double t_common = choice.t_common;
  const SplitShares k = splitShares(u);
  const MotionLimits1D limits_x = shareLimits(robot, k.x), limits_y = shareLimits(robot, k.y);
  out.x = planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), limits_x);
  out.y = planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), limits_y);
  out.alpha = 2.0 * std::atan(u);
  out.time = times.slower();
  out.synchronized = std::abs(times.x - times.y) <= kSyncTolerance_s;
  if (!out.synchronized && std::isfinite(t_common)) {
    // Stretch the axes to the common time: within its split limits, each arrives at exactly then.
    const Profile1D best_x = out.x, best_y = out.y;
    auto fitAxes = [&](double duration, Profile1D& x, Profile1D& y) {
      x = best_x.time == duration ? best_x : planMotion1DTimed(p0.x(), v0.x(), pt.x(), vt.x(), limits_x, duration);
      y = best_y.time == duration ? best_y : planMotion1DTimed(p0.y(), v0.y(), pt.y(), vt.y(), limits_y, duration);
      return std::isfinite(x.time) && std::isfinite(y.time);
    };
    Profile1D x, y;
    // On a gap's edge the closed form may miss by rounding: nudge later a little if it does.
    bool fits = fitAxes(t_common, x, y);
    for (int nudge = 0; nudge < 3 && !fits; ++nudge) {
      t_common += 1e-9 * (1.0 + t_common);
      fits = fitAxes(t_common, x, y);
    }
    if (fits) {
      out.x = x;
      out.y = y;
      out.time = t_common;
      out.synchronized = std::abs(x.time - y.time) <= kSyncTolerance_s;
    }
  }
  return out;
}

}  // namespace detail

inline Profile2D planMotion2D(const Vec2& p0_F, const Vec2& v0_F, const Vec2& p_target_F, const Vec2& v_target_F,
                                     const RobotParams& robot) {
  using namespace detail;
  SSL_DEMAND(allFinite(p0_F) && allFinite(v0_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  const AlphaSearch found = searchAlpha(p0_F, v0_F, p_target_F, v_target_F, robot);
  if (!found.reachable) {
    Profile2D out;
    out.reachable = false;
    out.synchronized = false;
    out.time = std::numeric_limits<double>::infinity();
    return out;
  }
  return buildProfile(chooseSplit(found, p0_F, v0_F, p_target_F, v_target_F, robot), p0_F, v0_F, p_target_F,
                      v_target_F, robot);
}

inline double predictRobotArrivalTime(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                             const Vec2& v_target_F, const RobotParams& robot) {
  using namespace detail;
  SSL_DEMAND(allFinite(p_robot_F) && allFinite(v_robot_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  // Times only; the profiles are built (and the axes stretched) only when the axes do not meet,
  // where the stretching may move the arrival time.
  const AlphaSearch found = searchAlpha(p_robot_F, v_robot_F, p_target_F, v_target_F, robot);
  if (!found.reachable) return std::numeric_limits<double>::infinity();
  const SplitChoice choice = chooseSplit(found, p_robot_F, v_robot_F, p_target_F, v_target_F, robot);
  if (std::abs(choice.times.x - choice.times.y) <= kSyncTolerance_s) return choice.times.slower();
  return buildProfile(choice, p_robot_F, v_robot_F, p_target_F, v_target_F, robot).time;
}

inline double robotArrivalTimeLowerBound(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                                const Vec2& v_target_F, const RobotParams& robot) {
  // Each axis alone with the full limits: a split profile stays within them, so it is no faster.
  const MotionLimits1D full{robot.v_max, robot.a_max};
  return std::max(motionTime1D(p_robot_F.x(), v_robot_F.x(), p_target_F.x(), v_target_F.x(), full),
                  motionTime1D(p_robot_F.y(), v_robot_F.y(), p_target_F.y(), v_target_F.y(), full));
}

}  // namespace ssl::reference_2d
