// The definitions of robot_motion_2d.hpp's SSL_HD functions: the one source of the 2D robot motion
// for the host and the CUDA device. Included by model/robot_motion_2d.hpp; include that header, not
// this one.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/error.hpp"
#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl {
namespace detail::motion_2d {

// The split is searched in u = tan(α/2) ∈ [0, 1], which gives cos α = (1 − u²)/(1 + u²) and
// sin α = 2u/(1 + u²) without trigonometry (the search evaluates many splits), and α = 2·atan(u)
// once at the end. The search stops when the bracket in u is this narrow (α changes by at most
// twice as much; well below what changes a time by kSyncTolerance_s at SSL speeds) or when the
// axes' times agree within kSyncTolerance_s.
inline constexpr double kSplitTolerance = 1e-10;
inline constexpr int kMaxBisectionSteps = 64;
// The search for the crossing stops when the axes' times agree within this [s]: far inside
// kSyncTolerance_s, so the time is the crossing's own to about as much.
inline constexpr double kSearchTolerance_s = 1e-7;
// Splits sampled where the bisection's split cannot be used as it is.
inline constexpr int kScanSplits = 32;
// Golden-section steps that narrow the best sampled split where the axes cannot meet: the
// bracket, two sample spacings wide, shrinks to 0.618^20 ≈ 1e-4 of that.
inline constexpr int kGoldenSteps = 20;
// The direct search for the split nearest the found one where the axes can arrive together
// (nearestFittingSplit): Brent's method on fitMargin until the bracket in u is this narrow, at
// most kMaxBoundarySteps steps. At SSL speeds a time moves by well under 1e-7 s over such a
// bracket, while the golden-section steps it replaces stop ~1e-6 of the range in u short of it.
inline constexpr double kBoundaryTolerance = 1e-9;
inline constexpr int kMaxBoundarySteps = 64;
// Where the slower axis's time changes by more than this [s] across that bracket, it jumps there.
inline constexpr double kBoundaryJump_s = 1e-6;
// How far into the side that fits boundaryChoice steps where the boundary's own split cannot be
// stretched (of the range in u): at SSL speeds a time moves by under 1e-7 s.
inline constexpr double kBoundaryBackoff = 1e-8;
// How far outside a boundary dipsBelow looks for the slower axis's time falling (of the range in u).
inline constexpr double kDipProbe = 1e-6;
// A scan split whose braking slower axis comes within this (relative) of a boundary's time may
// hide a dip below it between the scan's splits (seen beside a jump in that axis's time):
// dipsBelow counts it as one.
inline constexpr double kDipMargin = 0.01;
// A common time this close above the slower axis's (relative) is that time, up to the rounding of
// firstTimedArrival1D's brake + (t − brake).
inline constexpr double kCommonRounding = 1e-14;

// One query: its start and target, the robot's limits and their inverses (divided once a query).
struct Query2D {
  Vec2 p0, v0, pt, vt;  // [m], [m/s]
  RobotParams robot;
  double inv_v = 0, inv_a = 0;  // 1/v_max [s/m], 1/a_max [s²/m]
};

SSL_HD inline Query2D makeQuery(const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                                const RobotParams& robot) {
  return {p0, v0, pt, vt, robot, 1.0 / robot.v_max, 1.0 / robot.a_max};
}

using detail::motion_1d::SolveLimits;

// The axes' limits under split u = tan(α/2): x gets cos α = (1 − u²)/(1 + u²), y gets
// sin α = 2u/(1 + u²). The inverses of the shares, (1 + u²)/(1 − u²) and (1 + u²)/(2u), are
// divided from u directly, beside the shares, so that solving a split waits for one division, not
// two in a row. (A share of 0 gives limits of 0 and an unused, infinite inverse.)
struct SplitLimits {
  SolveLimits x, y;
};

SSL_HD inline SplitLimits splitLimits(const Query2D& q, double u) {
  const double u2 = u * u;
  const double w = 1.0 / (1.0 + u2);
  const double share_x = std::max(0.0, (1.0 - u2) * w), share_y = std::max(0.0, 2.0 * u * w);
  const double inv_x = (1.0 + u2) / (1.0 - u2), inv_y = (1.0 + u2) / (2.0 * u);
  return {{q.robot.v_max * share_x, q.robot.a_max * share_x, q.inv_v * inv_x, q.inv_a * inv_x},
          {q.robot.v_max * share_y, q.robot.a_max * share_y, q.inv_v * inv_y, q.inv_a * inv_y}};
}

SSL_HD inline MotionLimits1D motionLimits(const SolveLimits& limits) { return {limits.v_max, limits.a_max}; }

// tan(α/2) of the angle with sin α = `sine`, cos α = `cosine` (both ≥ 0, not both 0).
SSL_HD inline double halfTangent(double sine, double cosine) { return sine / (1.0 + cosine); }

// The two axes' time-optimal times for a split (no segments built).
struct AxisTimes {
  double x = 0;
  double y = 0;
  SSL_HD double slower() const { return std::max(x, y); }
};

// The two axes' bang-bang solutions for a split (the numbers of their profiles, no segments).
struct SplitSolution {
  detail::motion_1d::BangBang1D x, y;
  SSL_HD AxisTimes times() const { return {x.time, y.time}; }
};

SSL_HD inline SplitSolution solveSplit(const Query2D& q, const SplitLimits& limits) {
  using detail::motion_1d::solveBangBang;
  return {solveBangBang(q.p0.x(), q.v0.x(), q.pt.x(), q.vt.x(), limits.x),
          solveBangBang(q.p0.y(), q.v0.y(), q.pt.y(), q.vt.y(), limits.y)};
}

// An axis's velocity at time t [s] on its bang-bang solution from v0 to v_target under
// acceleration limit a [m/s²]: piecewise linear through the ends of the brake, the ramp up, the
// cruise and the ramp down, each ramp at ±a (no division); v_target after.
SSL_HD inline double velocityOn(const detail::motion_1d::BangBang1D& b, double v0, double v_target, double a, double t) {
  using detail::motion_1d::sign;
  if (b.shape == Profile1DShape::kAtTarget) return v0;
  const double t1 = b.brake, t2 = t1 + b.ramp_up, t3 = t2 + b.cruise, t4 = t3 + b.ramp_down;
  if (t >= t4) return v_target;
  if (t >= t3) return b.vp + sign(v_target - b.vp) * a * (t - t3);
  if (t >= t2) return b.vp;
  if (t >= t1) return b.v_start + sign(b.vp - b.v_start) * a * (t - t1);
  return v0 - sign(v0) * a * t;
}

// Whether split u keeps the combined speed within v_max (+1e-9) until the slower axis arrives.
// Both axes are piecewise linear in v, so |v|² is convex between the ends of their pieces:
// checking those is exact. A split where no axis starts over its speed limit always passes
// (checked first, cheaply).
SSL_HD inline bool keepsSpeedLimit(const Query2D& q, const SplitLimits& limits, const SplitSolution& sol) {
  if (std::abs(q.v0.x()) <= limits.x.v_max && std::abs(q.v0.y()) <= limits.y.v_max) return true;
  const double t_end = std::max(sol.x.time, sol.y.time);
  if (!std::isfinite(t_end)) return false;
  const double bound = (q.robot.v_max + 1e-9) * (q.robot.v_max + 1e-9);
  auto within = [&](double t) {
    const double vx = velocityOn(sol.x, q.v0.x(), q.vt.x(), limits.x.a_max, t);
    const double vy = velocityOn(sol.y, q.v0.y(), q.vt.y(), limits.y.a_max, t);
    return vx * vx + vy * vy <= bound;
  };
  if (!within(0.0)) return false;
  for (const detail::motion_1d::BangBang1D* axis : {&sol.x, &sol.y}) {
    if (axis->shape == Profile1DShape::kAtTarget) continue;
    double end = 0;
    for (double piece : {axis->brake, axis->ramp_up, axis->cruise, axis->ramp_down}) {
      end += piece;
      if (piece > 0 && end <= t_end && !within(end)) return false;
    }
  }
  return true;
}

// One split solved: its limits and its axes' bang-bang solutions.
struct SolvedSplit {
  double u = 0;  ///< tan(α/2)
  SplitLimits limits;
  SplitSolution solution;
};

SSL_HD inline SolvedSplit solvedSplit(const Query2D& q, double u) {
  const SplitLimits limits = splitLimits(q, u);
  return {u, limits, solveSplit(q, limits)};
}

struct AlphaSearch {
  bool reachable = true;
  double u = 0;  ///< the split found, tan(α/2)
  AxisTimes times;
  double range_lo = 0, range_hi = 0;  ///< the u range where each axis can reach its target velocity
  SolvedSplit split;  ///< the split found, solved (chooseSplit uses it as it is)
};

// The first time [s] at which both axes of split u can arrive together, given their time-optimal
// `times` there (∞ when never). An axis fits from its time-optimal time on, except in at most one
// gap where, moving fast close to its target, it must turn and come back (firstTimedArrival1D):
// where the slower time falls in the early axis's gap, step past it, and on until both fit.
SSL_HD inline double commonArrivalTime(const Query2D& q, const SplitLimits& limits, const AxisTimes& times) {
  double t_fit = times.slower();
  if (std::abs(times.x - times.y) <= kSyncTolerance_s) return t_fit;  // they meet: nothing to stretch
  using detail::motion_1d::firstTimedArrivalWith;
  const Vec2 &p0 = q.p0, &v0 = q.v0, &pt = q.pt, &vt = q.vt;
  for (int round = 0; round < 4 && std::isfinite(t_fit); ++round) {  // one gap an axis: two rounds suffice
    const double tx = times.x == t_fit ? t_fit : firstTimedArrivalWith(p0.x(), v0.x(), pt.x(), vt.x(), limits.x, t_fit);
    const double ty = times.y == t_fit ? t_fit : firstTimedArrivalWith(p0.y(), v0.y(), pt.y(), vt.y(), limits.y, t_fit);
    const double next = std::max(tx, ty);
    if (!(next > t_fit)) break;
    t_fit = next;
  }
  return t_fit;
}

// From a start within v_max, the splits where neither axis starts faster than its share of v_max:
// u ∈ [y_capped, x_capped], where sin α = |v0_y|/v_max and cos α = |v0_x|/v_max (y_capped ≤
// x_capped, since |v0| ≤ v_max). Below it y brakes first, above it x does.
struct UncappedSplits {
  double y_capped = 0, x_capped = 1;
};

SSL_HD inline UncappedSplits uncappedSplits(const Query2D& q) {
  const double sin_y = std::min(1.0, std::abs(q.v0.y()) * q.inv_v), cos_x = std::min(1.0, std::abs(q.v0.x()) * q.inv_v);
  return {halfTangent(sin_y, std::sqrt(std::max(0.0, 1.0 - sin_y * sin_y))),
          halfTangent(std::sqrt(std::max(0.0, 1.0 - cos_x * cos_x)), cos_x)};
}

// The split angle whose axes' times are closest to equal (or, without a crossing, the end where
// the slower axis is fastest).
SSL_HD inline AlphaSearch searchAlpha(const Query2D& q) {
  AlphaSearch result;
  const RobotParams& robot = q.robot;
  const Vec2& v_target_F = q.vt;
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

  // The best split is where f(u) = Tx − Ty crosses zero, the slower axis fastest there; without a
  // sign change between the ends, the better end. It is found by regula falsi (Illinois) from the
  // direction of the move, in a bracket [a, b] with f(a) < 0 < f(b):
  // - From a start within v_max, on the splits where neither axis starts faster than its share of
  //   v_max (uncappedSplits), each axis's time is the time-optimal one within its limits, which
  //   shrink with its share: Tx never decreases with u, Ty never increases, and f has one crossing
  //   there if it changes sign. Nor can a split outside do better: where y starts over its share
  //   it brakes first, which keeps |v_y| ≤ |v0_y| and |a_y| ≤ its share of a_max, so Ty there is no
  //   less than at the split where |v0_y| is exactly y's share (the time-optimal time under those
  //   limits), which is no less than at the crossing; likewise x. So where f changes sign there,
  //   that is the bracket (the ends of the range need not be evaluated), and the search goes on to
  //   kSearchTolerance_s: the time is the crossing's, to about as much.
  // - Otherwise (a start over v_max, or no sign change where no axis brakes), the brakes make f
  //   jump and turn: it may cross zero more than once, and which crossing a search finds depends
  //   on its steps. There the bracket is the range and the search stops at kSyncTolerance_s, as
  //   before issue #16: the same steps, and so the same answers.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  AxisTimes best{kInf, kInf};
  SolvedSplit best_split;
  best_split.u = lo;
  auto evaluate = [&](double u) {
    const SolvedSplit split = solvedSplit(q, u);
    const AxisTimes t = split.solution.times();
    if (t.slower() < best.slower()) {
      best = t;
      best_split = split;
    }
    return t.x - t.y;
  };
  // The bracket [a, b], f(a) < 0 < f(b) once the search runs: first, from a start within v_max,
  // the splits where neither axis brakes, if f changes sign there (whatever its sign at the ends
  // of the range: the crossing there is the best split); else the range, as before issue #16.
  double a = 1, b = 0, fa = 0, fb = 0;
  // The ends' solutions, kept where the fallback below needs the same split again.
  SolvedSplit split_a, split_b;
  bool ends_solved = false;
  if (q.v0.norm() <= robot.v_max) {
    const UncappedSplits uncapped = uncappedSplits(q);
    a = std::max(lo, uncapped.y_capped);
    b = std::min(hi, uncapped.x_capped);
    if (a < b) {
      split_a = solvedSplit(q, a);
      split_b = solvedSplit(q, b);
      ends_solved = true;
      for (const SolvedSplit* end : {&split_a, &split_b}) {
        const AxisTimes t = end->solution.times();
        if (t.slower() < best.slower()) {
          best = t;
          best_split = *end;
        }
      }
      fa = split_a.solution.x.time - split_a.solution.y.time;
      fb = split_b.solution.x.time - split_b.solution.y.time;
    }
  }
  double tolerance = kSearchTolerance_s;
  // At most `max_steps` steps: enough for a kSplitTolerance bracket even on a jump of f (which
  // regula falsi narrows by the bisections alone), where the answer must be the crossing's own; as
  // before issue #16 otherwise.
  int max_steps = 2 * kMaxBisectionSteps;
  if (!(a < b && fa < 0 && fb > 0)) {
    const SolvedSplit split_lo = ends_solved && a == lo ? split_a : solvedSplit(q, lo);
    const SolvedSplit split_hi = ends_solved && b == hi ? split_b : solvedSplit(q, hi);
    const AxisTimes t_lo = split_lo.solution.times(), t_hi = split_hi.solution.times();
    best = t_lo.slower() <= t_hi.slower() ? t_lo : t_hi;
    best_split = t_lo.slower() <= t_hi.slower() ? split_lo : split_hi;
    a = lo;
    b = hi;
    fa = t_lo.x - t_lo.y;
    fb = t_hi.x - t_hi.y;
    tolerance = kSyncTolerance_s;
    max_steps = kMaxBisectionSteps;
  }
  if (fa < 0 && fb > 0) {
    // First guess: the direction of the move, exact for moves from and to rest with the axes'
    // distances in the ratio tan α; it splits the bracket before regula falsi starts.
    const Vec2 d = q.pt - q.p0;
    const double distance = d.norm();
    const double guess = distance > 0 ? halfTangent(std::abs(d.y()) / distance, std::abs(d.x()) / distance) : 0.0;
    if (guess > a && guess < b) {
      const double f = evaluate(guess);
      if (f > 0) {
        b = guess;
        fb = f;
      } else {
        a = guess;
        fa = f;
      }
    }
  }
  if (tolerance == kSearchTolerance_s && fa < 0 && fb > 0 && std::abs(best.x - best.y) > tolerance) {
    // Brent's method: inverse quadratic interpolation or a secant step where it stays well inside
    // the bracket and shrinks it fast enough, else bisection (so a jump in f is bracketed like a
    // root, and every value used is finite).
    double c = a, fc = fa, e = b - a;  // c: the previous b; e: the step before the last
    bool bisected = true;
    for (int step = 0; step < max_steps && b - a > kSplitTolerance; ++step) {
      // The end with the smaller |f| is the current estimate.
      const bool b_better = std::abs(fb) <= std::abs(fa);
      const double x = b_better ? b : a, fx = b_better ? fb : fa;
      const double y = b_better ? a : b, fy = b_better ? fa : fb;
      double next = 0.5 * (a + b);
      bool bisect = true;
      if (std::isfinite(fx) && std::isfinite(fy) && std::isfinite(fc)) {
        double trial;
        if (fc != fx && fc != fy && c != x && c != y) {
          trial = x * fy * fc / ((fx - fy) * (fx - fc)) + y * fx * fc / ((fy - fx) * (fy - fc)) +
                  c * fx * fy / ((fc - fx) * (fc - fy));
        } else {
          trial = x - fx * (x - y) / (fx - fy);
        }
        const double inner = x + 0.75 * (y - x);  // within 3/4 of the bracket from the estimate
        const bool inside = (trial - x) * (trial - inner) < 0;
        const double limit = 0.5 * std::abs(bisected ? b - a : e);
        if (inside && std::abs(trial - x) < limit) {
          next = trial;
          bisect = false;
        }
      }
      e = std::abs(next - x);
      bisected = bisect;
      c = x;
      fc = fx;
      const double f = evaluate(next);
      if (std::abs(f) <= tolerance) break;
      if (f > 0) {
        b = next;
        fb = f;
      } else {
        a = next;
        fa = f;
      }
    }
  } else if (fa < 0 && fb > 0 && std::abs(best.x - best.y) > tolerance) {
    // Regula falsi (Illinois), with a bisection step whenever a value is infinite or the bracket
    // fails to halve in four steps, so a jump in f is bracketed like a root.
    int side = 0;
    double width = b - a;
    for (int step = 0; step < max_steps && b - a > kSplitTolerance; ++step) {
      const bool finite = std::isfinite(fa) && std::isfinite(fb);
      double mid = finite ? (a * fb - b * fa) / (fb - fa) : 0.5 * (a + b);
      if (!(mid > a && mid < b) || (step % 4 == 3 && b - a > 0.5 * width)) mid = 0.5 * (a + b);
      if (step % 4 == 3) width = b - a;
      const double f = evaluate(mid);
      if (std::abs(f) <= tolerance) break;
      if (f > 0) {
        b = mid;
        fb = f;
        if (side == 1) fa *= 0.5;
        side = 1;
      } else {
        a = mid;
        fa = f;
        if (side == -1) fb *= 0.5;
        side = -1;
      }
    }
  }
  if (!(best.slower() < kInf)) best_split = solvedSplit(q, best_split.u);  // no finite split: lo as it is
  result.u = best_split.u;
  result.times = best;
  result.split = best_split;
  return result;
}

// The split to plan with, and the common arrival time of its axes (∞ where none fits).
struct SplitChoice {
  double u = 0;
  AxisTimes times;
  double t_common = 0;
  bool stretched = false;  ///< t_common is stretchAxes's own answer for this split already
};

// How far split s is from letting its axes arrive together at its slower axis's time, as
// commonArrivalTime and keepsSpeedLimit judge it: ≤ 0 where the early axis can wait for the slower
// one (its timed profile reaches the target at that time, firstTimedArrival1D's test: the distance
// within the range its cruise velocities cover, to the same tolerance) and, from a start within
// v_max (`check_speed`), the combined speed stays within v_max (at the ends of the axes' pieces,
// keepsSpeedLimit's points); > 0 where not, growing with the shortfall. Unlike those tests it is
// continuous in u where the solutions are (the shortfall in metres per metre of the distance, the
// excess of |v|² per v_max²), so that a root search can find where a split starts to fit. At least
// −1; ∞ where the slower axis never arrives. `waits_past_gap`, where given, receives whether only
// the early axis's fit fails (so that it can still wait past its gap, commonArrivalTime).
SSL_HD inline double fitMargin(const Query2D& q, const SolvedSplit& s, bool check_speed, bool* waits_past_gap = nullptr) {
  using detail::motion_1d::BangBang1D;
  using detail::motion_1d::sign;
  const AxisTimes times = s.solution.times();
  const double t_end = times.slower();
  if (!(t_end < std::numeric_limits<double>::infinity())) return std::numeric_limits<double>::infinity();
  double margin = -1.0;
  if (std::abs(times.x - times.y) > kSyncTolerance_s) {
    // Case: the axes do not meet. The early axis stretched to t_end (firstTimedArrivalWith's
    // arithmetic, to the point where it tests the distance).
    const bool x_early = times.x < times.y;
    const SolveLimits& limits = x_early ? s.limits.x : s.limits.y;
    double p0 = x_early ? q.p0.x() : q.p0.y(), v0 = x_early ? q.v0.x() : q.v0.y();
    const double pt = x_early ? q.pt.x() : q.pt.y(), vt = x_early ? q.vt.x() : q.vt.y();
    if (!(p0 == pt && v0 == 0 && vt == 0)) {
      const double a = limits.a_max, v_max = limits.v_max;
      double brake = 0;
      if (std::abs(v0) > v_max) {
        brake = (std::abs(v0) - v_max) / a;
        p0 += 0.5 * (v0 + sign(v0) * v_max) * brake;
        v0 = sign(v0) * v_max;
      }
      const double d = pt - p0;
      const double duration = std::max(t_end - brake, std::abs(vt - v0) * limits.inv_a);
      const detail::motion_1d::TimedDistanceRange range =
          detail::motion_1d::timedDistanceRange(v0, vt, a, limits.inv_a, v_max, duration);
      const double tol = detail::motion_1d::kEndPositionTolerance_m_per_m * (1.0 + std::abs(d));
      const double shortfall = std::max(d - (range.hi + tol), (range.lo - tol) - d);
      margin = std::max(margin, shortfall / (1.0 + std::abs(d)));
    }
  }
  const double gap_margin = margin;
  if (check_speed) {
    // keepsSpeedLimit's points while an axis still brakes from over its share of v_max: only then
    // can the speed exceed v_max (after its brake an axis stays within its share, and both within
    // their shares keep |v| ≤ v_max). Leaving out the later points (a cruise of both axes at their
    // shares is at v_max exactly, for every split) keeps the margin from being flat at 0 where
    // the split fits; the points kept move with u, and so does the margin, continuously.
    const double bound = (q.robot.v_max + 1e-9) * (q.robot.v_max + 1e-9);
    const double braking_until = std::min(t_end, std::max(s.solution.x.brake, s.solution.y.brake));
    double largest = q.v0.squaredNorm();
    for (const BangBang1D* axis : {&s.solution.x, &s.solution.y}) {
      if (axis->shape == Profile1DShape::kAtTarget) continue;
      double end = 0;
      for (double piece : {axis->brake, axis->ramp_up, axis->cruise, axis->ramp_down}) {
        end += piece;
        if (end > braking_until) break;
        if (piece > 0) {
          const double vx = velocityOn(s.solution.x, q.v0.x(), q.vt.x(), s.limits.x.a_max, end);
          const double vy = velocityOn(s.solution.y, q.v0.y(), q.vt.y(), s.limits.y.a_max, end);
          largest = std::max(largest, vx * vx + vy * vy);
        }
      }
    }
    margin = std::max(margin, (largest - bound) / bound);
  }
  // Where only the early axis's fit fails, it can still wait past its gap (commonArrivalTime).
  if (waits_past_gap != nullptr) *waits_past_gap = gap_margin > 0 && margin == gap_margin;
  return margin;
}

// The boundary between split `out` (does not fit: margin f_out > 0) and split `in` (fits: margin
// f_in ≤ 0) by Brent's method (Brent–Dekker) on fitMargin, to kBoundaryTolerance in u. The margin
// is smooth where a split does not fit but may be flat where it does (the speed touching v_max
// along a cruise) and has kinks (where the speed limit and the early axis's fit trade places), so
// interpolation steps alternate with bisections whenever they fail to shrink the bracket fast
// enough. On return `in` and `out` are the bracket's ends, within the tolerance of each other.
SSL_HD inline void boundaryBetween(const Query2D& q, bool check_speed, SolvedSplit& out, double f_out, SolvedSplit& in,
                                   double f_in) {
  // Brent's names: b the best estimate, c the other end of the bracket, a the previous b.
  SolvedSplit at_a = out, at_b = in, at_c = out;
  double a = out.u, fa = f_out, b = in.u, fb = f_in, c = out.u, fc = f_out;
  double d = b - a, e = d;
  for (int step = 0; step < kMaxBoundarySteps; ++step) {
    if ((fb > 0) == (fc > 0)) {
      c = a;
      fc = fa;
      at_c = at_a;
      d = e = b - a;
    }
    if (std::abs(fc) < std::abs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
      at_a = at_b;
      at_b = at_c;
      at_c = at_a;
    }
    const double tol = 0.5 * kBoundaryTolerance;
    const double xm = 0.5 * (c - b);
    if (std::abs(xm) <= tol || fb == 0) break;
    if (std::abs(e) >= tol && std::abs(fa) > std::abs(fb)) {
      // Case: interpolation, inverse quadratic through a, b, c where they differ, else secant.
      const double s = fb / fa;
      double p, r;
      if (a == c) {
        p = 2.0 * xm * s;
        r = 1.0 - s;
      } else {
        const double t = fa / fc, w = fb / fc;
        p = s * (2.0 * xm * t * (t - w) - (b - a) * (w - 1.0));
        r = (t - 1.0) * (w - 1.0) * (s - 1.0);
      }
      if (p > 0) r = -r;
      p = std::abs(p);
      if (2.0 * p < std::min(3.0 * xm * r - std::abs(tol * r), std::abs(e * r))) {
        e = d;
        d = p / r;
      } else {
        d = xm;
        e = d;
      }
    } else {
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    at_a = at_b;
    b += std::abs(d) > tol ? d : (xm > 0 ? tol : -tol);
    at_b = solvedSplit(q, b);
    fb = fitMargin(q, at_b, check_speed);
  }
  // [b, c] straddles the boundary: one end fits (margin ≤ 0), the other does not.
  in = fb <= 0 ? at_b : at_c;
  out = fb <= 0 ? at_c : at_b;
}

SSL_HD inline double stretchAxes(const Query2D& q, const SplitChoice& choice, Profile1D* x, Profile1D* y);

// The boundary's split `fit` (next to `no_fit`, which does not fit; both from boundaryBetween) as
// the choice of its side (`below` the found split or above it), where the reasoning that makes it
// the side's best holds: the slower axis there is the one whose share shrinks outwards (else the
// axes may cross again), its time does not jump across the bracket, commonArrivalTime agrees that
// it fits (and keepsSpeedLimit, from a start within v_max), and the axes can be stretched to the
// common time (stretchAxes). On a gap's edge the last may fail by rounding (a later time falls
// into the gap): a split kBoundaryBackoff of the range further into the side is tried instead.
SSL_HD inline bool boundaryChoice(const Query2D& q, const AlphaSearch& found, bool check_speed, bool below,
                                  const SolvedSplit& fit, const SolvedSplit& no_fit, SplitChoice& choice) {
  auto accept = [&](const SolvedSplit& split) {
    const AxisTimes times = split.solution.times();
    if (below ? !(times.y >= times.x) : !(times.x >= times.y)) return false;
    if (check_speed && !keepsSpeedLimit(q, split.limits, split.solution)) return false;
    const double common = commonArrivalTime(q, split.limits, times);
    if (!(common <= times.slower() * (1.0 + kCommonRounding))) return false;
    choice = {split.u, times, common};
    if (std::abs(times.x - times.y) <= kSyncTolerance_s) return true;
    const double stretched = stretchAxes(q, choice, nullptr, nullptr);
    if (!std::isfinite(stretched)) return false;
    choice.t_common = stretched;  // (the query need not stretch them again)
    choice.stretched = true;
    return true;
  };
  const double slower = fit.solution.times().slower();
  if (!(std::abs(slower - no_fit.solution.times().slower()) <= kBoundaryJump_s)) return false;
  if (accept(fit)) return true;
  const double u = fit.u + (below ? -1.0 : 1.0) * kBoundaryBackoff * (found.range_hi - found.range_lo);
  if (!(u >= found.range_lo && u <= found.range_hi)) return false;
  const SolvedSplit deeper = solvedSplit(q, u);
  return fitMargin(q, deeper, check_speed) <= 0 && accept(deeper);
}

// Whether the slower axis (y below the found split, x above it) may dip below `t` [s] outwards of
// `from` towards `end`, where that axis starts over its share of v_max (there its time need not
// grow outwards; elsewhere it does, and cannot dip below its time at `from`): its time falls just
// outside `from` (by kDipProbe of the range), or at one of the scan's splits (kScanSplits + 1,
// evenly spaced) it comes within kDipMargin of `t`. Only that axis is solved.
SSL_HD inline bool dipsBelow(const Query2D& q, const AlphaSearch& found, double from, double end, bool below,
                             double t) {
  const double lo = found.range_lo, hi = found.range_hi;
  if (!(hi > lo)) return false;
  auto slowerAxisTime = [&](double u, double otherwise) {
    const SplitLimits limits = splitLimits(q, u);
    if (below) {
      return std::abs(q.v0.y()) > limits.y.v_max
                 ? detail::motion_1d::solveBangBang(q.p0.y(), q.v0.y(), q.pt.y(), q.vt.y(), limits.y).time
                 : otherwise;
    }
    return std::abs(q.v0.x()) > limits.x.v_max
               ? detail::motion_1d::solveBangBang(q.p0.x(), q.v0.x(), q.pt.x(), q.vt.x(), limits.x).time
               : otherwise;
  };
  // Next to `from`: the time must not fall outwards (a dip may lie between the scan's splits).
  const double step = kDipProbe * (hi - lo) * (below ? -1.0 : 1.0);
  if (slowerAxisTime(from + step, t) < slowerAxisTime(from, t)) return true;
  const double position = (from - lo) / (hi - lo) * kScanSplits;
  const int first = below ? static_cast<int>(std::ceil(position)) - 1 : static_cast<int>(std::floor(position)) + 1;
  for (int i = first; i >= 0 && i <= kScanSplits; i += below ? -1 : 1) {
    const double u = lo + (hi - lo) * i / kScanSplits;
    if (below ? !(u < from && u >= end) : !(u > from && u <= end)) continue;
    if (slowerAxisTime(u, std::numeric_limits<double>::infinity()) < t * (1.0 + kDipMargin)) return true;
  }
  return false;
}

// What nearestFittingSplit found: the best split; nothing it can vouch for (the scan decides); or
// that none of the scan's own splits fits or can wait past a gap (so that the scan's samples
// would all be ∞, and only its narrowing around the found split remains).
enum class DirectSplit { kFound, kScan, kNoneOnGrid };

// Where the split searchAlpha found cannot be used as it is (chooseSplit), the best split directly,
// with the scan's answer or a better one (issue #16: the scan took 55 % of the 2D query's time for
// 7 % of the queries). On each side of the found split u0, the split nearest it where its axes can
// arrive together at its slower axis's time: nearer splits do not fit, and farther ones are slower
// in their slower axis, which is the one whose share shrinks outwards (y below u0, x above it),
// where its time grows outwards. The bracket for the boundary (boundaryBetween): the first of the
// scan's own splits (kScanSplits + 1, evenly spaced, the ends of the range included) from u0
// outwards that fits, and the one before it, leaving a side once its slower axis is no sooner than
// the best time so far. The best of the sides is the answer. Returns false, for the scan to decide, where that
// reasoning may not hold or finds nothing:
// - the found split's margin says it fits (it failed by rounding) or is infinite;
// - a side where nothing fits at its slower axis's time but a split can wait past a gap (its
//   common time, later than its slower axis's, may be the best);
// - the boundary's split failing boundaryChoice's checks (a jump in the slower axis's time, the
//   wrong axis slower, a split that does not fit or stretch after all);
// - the slower axis's time falling outwards somewhere beyond the boundary, where it brakes from
//   over its share (dipsBelow: next to the boundary, and at the scan's splits to within
//   kDipMargin);
// - no side with a split that fits (kNoneOnGrid where every scan split was tried).
SSL_HD inline DirectSplit nearestFittingSplit(const Query2D& q, const AlphaSearch& found, bool check_speed,
                                              SplitChoice& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double m0 = fitMargin(q, found.split, check_speed);
  if (!(m0 > 0 && m0 < kInf)) return DirectSplit::kScan;
  const double lo = found.range_lo, hi = found.range_hi, u0 = found.u;
  SplitChoice best{u0, found.times, kInf};
  bool none_on_grid = true;  // every scan split on every side tried, none fits or can wait
  for (const double end : {lo, hi}) {
    if (end == u0) continue;
    const bool below = end < u0;
    // March the scan's splits from u0 outwards, then the end: the first that fits brackets the
    // boundary nearest u0 (the margin may dip below 0 and rise again between u0 and the end).
    SolvedSplit fit, no_fit = found.split;
    double f_fit = 0, f_no_fit = m0;
    bool found_fit = false, pruned = false;
    bool stretchable = false;  // a split on this side where the early axis can wait past its gap
    const int first = below ? static_cast<int>(std::ceil((u0 - lo) / (hi - lo) * kScanSplits)) - 1
                            : static_cast<int>(std::floor((u0 - lo) / (hi - lo) * kScanSplits)) + 1;
    for (int i = first; i >= 0 && i <= kScanSplits; i += below ? -1 : 1) {
      const double u = i == 0 ? lo : i == kScanSplits ? hi : lo + (hi - lo) * i / kScanSplits;
      if (below ? !(u < u0) : !(u > u0)) continue;
      const SolvedSplit split = solvedSplit(q, u);
      if (!(split.solution.times().slower() < best.t_common)) {
        // No sooner further out, where the slower axis's time grows outwards.
        if (dipsBelow(q, found, u, below ? lo : hi, below, best.t_common)) return DirectSplit::kScan;
        pruned = true;
        break;
      }
      bool waits = false;
      const double f = fitMargin(q, split, check_speed, &waits);
      stretchable = stretchable || waits;
      if (f <= 0) {
        fit = split;
        f_fit = f;
        found_fit = true;
        break;
      }
      no_fit = split;
      f_no_fit = f;
    }
    // Nothing fits on this side at its slower axis's time; where a split can wait past a gap,
    // its common time may still be the best: the scan decides.
    if (!found_fit) {
      if (stretchable && !pruned) return DirectSplit::kScan;
      none_on_grid = none_on_grid && !pruned;
      continue;
    }
    none_on_grid = false;
    boundaryBetween(q, check_speed, no_fit, f_no_fit, fit, f_fit);
    SplitChoice side;
    if (!boundaryChoice(q, found, check_speed, below, fit, no_fit, side)) return DirectSplit::kScan;
    if (dipsBelow(q, found, side.u, end, below, side.t_common)) return DirectSplit::kScan;
    if (side.t_common < best.t_common) best = side;
  }
  if (!(best.t_common < kInf)) return none_on_grid ? DirectSplit::kNoneOnGrid : DirectSplit::kScan;
  out = best;  // (only then: the caller's choice holds the found split's own common time)
  return DirectSplit::kFound;
}

// In the scan (chooseSplit), where its best sample fits at its slower axis's time and the sample
// next to it towards the found split does not: the boundary between them (boundaryBetween), which
// the golden-section steps would narrow down to, found directly. The same checks as
// nearestFittingSplit's, and a start within v_max (from over it an axis's time need not be
// monotone beyond the sample); false (the golden-section steps decide) where one fails.
SSL_HD inline bool boundaryNextTo(const Query2D& q, const AlphaSearch& found, bool check_speed, SplitChoice& best) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double lo = found.range_lo, hi = found.range_hi, u0 = found.u;
  if (!(best.t_common < kInf && best.t_common <= best.times.slower() * (1.0 + kCommonRounding))) return false;
  if (!check_speed || best.u == u0 || !(hi > lo)) return false;
  const bool below = best.u < u0;
  SolvedSplit in = solvedSplit(q, best.u);
  const double f_in = fitMargin(q, in, check_speed);
  if (!(f_in <= 0)) return false;
  const double i = std::round((best.u - lo) / (hi - lo) * kScanSplits) + (below ? 1 : -1);
  const double u_next = lo + (hi - lo) * i / kScanSplits;
  SolvedSplit out = (below ? u_next < u0 : u_next > u0) ? solvedSplit(q, u_next) : found.split;
  const double f_out = fitMargin(q, out, check_speed);
  if (!(f_out > 0 && f_out < kInf)) return false;
  boundaryBetween(q, check_speed, out, f_out, in, f_in);
  // Where the split next to the boundary can wait past a gap, its common time may be the sooner
  // (the golden-section steps weigh it).
  bool waits = false;
  fitMargin(q, out, check_speed, &waits);
  if (waits) return false;
  SplitChoice choice;
  if (!boundaryChoice(q, found, check_speed, below, in, out, choice)) return false;
  if (choice.t_common < best.t_common) best = choice;
  return true;
}

// The split searchAlpha found where its axes can arrive together as they are; else the best split
// by common arrival time. Splits that leave |v| ≤ v_max from a start within it do not count.
SSL_HD inline SplitChoice chooseSplit(const Query2D& q, const AlphaSearch& found) {
  const bool check_speed = q.v0.norm() <= q.robot.v_max;
  // The common arrival time of split u whose limits and solution are given; ∞ where it leaves the
  // circle from a start within it.
  auto commonOf = [&](const SplitLimits& limits, const SplitSolution& sol) {
    if (check_speed && !keepsSpeedLimit(q, limits, sol)) return std::numeric_limits<double>::infinity();
    return commonArrivalTime(q, limits, sol.times());
  };
  SplitChoice best{found.u, found.times, commonOf(found.split.limits, found.split.solution)};
  if (best.t_common <= found.times.slower()) return best;
  const DirectSplit direct = nearestFittingSplit(q, found, check_speed, best);
  if (direct == DirectSplit::kFound) return best;
  // The split found cannot be used as it is: the early axis cannot wait for the slower one
  // without turning back, or the split leaves the circle. Another split, slower in its slower
  // axis, may let both arrive together sooner: the nearest that fits on either side, found
  // directly where that is provably the best (nearestFittingSplit); else take the best of
  // kScanSplits + 1 splits evenly spaced in u, then narrow the best one's neighbourhood: to the
  // boundary next to it where that is what the narrowing would find (boundaryNextTo), else by
  // golden-section steps.
  // The common time of split u, for the golden-section steps below, where it is compared with
  // `kept`, the other point's: a split whose slower axis is already later than `kept` is the
  // worse of the two whatever its common time (which is no sooner), cannot be the best, and is
  // dropped by the next step, so its slower axis's time stands in for its common time (its axes
  // are not stretched).
  auto consider = [&](double u, double kept) {
    const SolvedSplit split = solvedSplit(q, u);
    const double slower = split.solution.times().slower();
    if (slower > kept) return slower;
    const double common = commonOf(split.limits, split.solution);
    if (common < best.t_common) best = {u, split.solution.times(), common};
    return common;
  };
  const double lo = found.range_lo, hi = found.range_hi;
  const double width = (hi - lo) / kScanSplits;
  // (Where no scan split fits or can wait past a gap and the found split leaves the circle, every
  // sample would be ∞: straight to the narrowing around the found split.)
  const bool samples_all_infinite = direct == DirectSplit::kNoneOnGrid && !std::isfinite(best.t_common);
  for (int i = 0; i <= kScanSplits && !samples_all_infinite; ++i) {
    // A split whose slower axis is no sooner than the best common time so far cannot be better:
    // its common time is at least its slower axis's (the samples' values are not used further).
    const double u = lo + (hi - lo) * i / kScanSplits;
    const SplitLimits limits = splitLimits(q, u);
    const SplitSolution sol = solveSplit(q, limits);
    if (!(sol.times().slower() < best.t_common)) continue;
    const double common = commonOf(limits, sol);
    if (common < best.t_common) best = {u, sol.times(), common};
  }
  if (width > 0 && !boundaryNextTo(q, found, check_speed, best)) {
    // Golden-section search around the best so far: one new split a step, the other kept.
    constexpr double kGolden = 0.6180339887498949;
    double left = std::max(lo, best.u - width), right = std::min(hi, best.u + width);
    double m1 = right - kGolden * (right - left), m2 = left + kGolden * (right - left);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double c1 = consider(m1, kInf), c2 = consider(m2, kInf);
    for (int step = 0; step < kGoldenSteps; ++step) {
      if (c1 <= c2) {
        right = m2;
        m2 = m1;
        c2 = c1;
        m1 = right - kGolden * (right - left);
        c1 = consider(m1, c2);
      } else {
        left = m1;
        m1 = m2;
        c1 = c2;
        m2 = left + kGolden * (right - left);
        c2 = consider(m2, c1);
      }
    }
  }
  if (!std::isfinite(best.t_common)) best = {found.u, found.times, best.t_common};  // nothing fits
  return best;
}

// The axes of the chosen split stretched to their common arrival time: each arrives at exactly
// then within its split limits (planMotion1DTimed; the axis whose own time it is keeps its
// time-optimal profile). On a gap's edge the closed form may miss by rounding: nudged later a
// little if it does. Returns the time, or ∞ where they cannot be stretched; `x` and `y`, where
// given, receive the profiles (predictRobotArrivalTime needs the time only).
SSL_HD inline double stretchAxes(const Query2D& q, const SplitChoice& choice, Profile1D* x, Profile1D* y) {
  const Vec2 &p0 = q.p0, &v0 = q.v0, &pt = q.pt, &vt = q.vt;
  const SplitLimits limits = splitLimits(q, choice.u);
  const MotionLimits1D limits_x = motionLimits(limits.x), limits_y = motionLimits(limits.y);
  auto fits = [&](double duration) {
    bool fit = true;
    if (choice.times.x == duration) {
      if (x != nullptr) *x = detail::motion_1d::planWith(p0.x(), v0.x(), pt.x(), vt.x(), limits.x);
    } else {
      const Profile1D timed = planMotion1DTimed(p0.x(), v0.x(), pt.x(), vt.x(), limits_x, duration);
      fit = std::isfinite(timed.time);
      if (x != nullptr) *x = timed;
    }
    if (!fit) return false;
    if (choice.times.y == duration) {
      if (y != nullptr) *y = detail::motion_1d::planWith(p0.y(), v0.y(), pt.y(), vt.y(), limits.y);
    } else {
      const Profile1D timed = planMotion1DTimed(p0.y(), v0.y(), pt.y(), vt.y(), limits_y, duration);
      fit = std::isfinite(timed.time);
      if (y != nullptr) *y = timed;
    }
    return fit;
  };
  double t_common = choice.t_common;
  if (!std::isfinite(t_common)) return t_common;
  if (fits(t_common)) return t_common;
  for (int nudge = 0; nudge < 3; ++nudge) {
    t_common += 1e-9 * (1.0 + t_common);
    if (fits(t_common)) return t_common;
  }
  return std::numeric_limits<double>::infinity();
}

// The profiles for the chosen split, the axes stretched to their common arrival time where needed.
SSL_HD inline Profile2D buildProfile(const Query2D& q, const SplitChoice& choice) {
  Profile2D out;
  const AxisTimes& times = choice.times;
  const SplitLimits limits = splitLimits(q, choice.u);
  out.x = detail::motion_1d::planWith(q.p0.x(), q.v0.x(), q.pt.x(), q.vt.x(), limits.x);
  out.y = detail::motion_1d::planWith(q.p0.y(), q.v0.y(), q.pt.y(), q.vt.y(), limits.y);
  out.alpha = 2.0 * std::atan(choice.u);
  out.time = times.slower();
  out.synchronized = std::abs(times.x - times.y) <= kSyncTolerance_s;
  if (!out.synchronized) {
    Profile1D x, y;
    const double t_common = stretchAxes(q, choice, &x, &y);
    if (std::isfinite(t_common)) {
      out.x = x;
      out.y = y;
      out.time = t_common;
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
  const Query2D q = makeQuery(p0_F, v0_F, p_target_F, v_target_F, robot);
  const AlphaSearch found = searchAlpha(q);
  if (!found.reachable) {
    Profile2D out;
    out.reachable = false;
    out.synchronized = false;
    out.time = std::numeric_limits<double>::infinity();
    return out;
  }
  return buildProfile(q, chooseSplit(q, found));
}

SSL_HD inline double predictRobotArrivalTime(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                             const Vec2& v_target_F, const RobotParams& robot) {
  using namespace detail::motion_2d;
  SSL_DEMAND(allFinite(p_robot_F) && allFinite(v_robot_F) && allFinite(p_target_F) && allFinite(v_target_F));
  SSL_DEMAND(robot.v_max > 0 && robot.a_max > 0);
  // Times only; the profiles are built (and the axes stretched) only when the axes do not meet,
  // where the stretching may move the arrival time.
  const Query2D q = makeQuery(p_robot_F, v_robot_F, p_target_F, v_target_F, robot);
  const AlphaSearch found = searchAlpha(q);
  if (!found.reachable) return std::numeric_limits<double>::infinity();
  const SplitChoice choice = chooseSplit(q, found);
  if (std::abs(choice.times.x - choice.times.y) <= kSyncTolerance_s) return choice.times.slower();
  if (choice.stretched) return choice.t_common;
  const double t_common = stretchAxes(q, choice, nullptr, nullptr);
  return std::isfinite(t_common) ? t_common : choice.times.slower();
}

SSL_HD inline double robotArrivalTimeLowerBound(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                                const Vec2& v_target_F, const RobotParams& robot) {
  // Each axis alone with the full limits: a split profile stays within them, so it is no faster.
  const MotionLimits1D full{robot.v_max, robot.a_max};
  return std::max(motionTime1D(p_robot_F.x(), v_robot_F.x(), p_target_F.x(), v_target_F.x(), full),
                  motionTime1D(p_robot_F.y(), v_robot_F.y(), p_target_F.y(), v_target_F.y(), full));
}

}  // namespace ssl
