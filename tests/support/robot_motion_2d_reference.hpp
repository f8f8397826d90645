// A frozen copy of the 2D robot motion as it was before issue #16 made it fast (commit 5031742,
// lib/model/robot_motion_2d_impl.hpp, and the 1D motion it calls, robot_motion_1d_impl.hpp): the oracle of tests/model/robot_motion_2d_speed_test.cpp,
// which compares 1,000,000 seeded queries of today's implementation with it. Test code only, never
// changed: the library's own source is lib/model/robot_motion_2d_impl.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/error.hpp"
#include "ssltool/model/robot_motion_2d.hpp"

namespace ssl::reference_2d {

// The 1D motion of commit 5031742 (lib/model/robot_motion_1d_impl.hpp), which the 2D motion below
// calls: its arithmetic too is the old one.
namespace detail_1d {

// Forward integration of the profile must land on the target within these (habit: accept a closed
// form only after integrating it back). Relative: per metre of the motion's extent, per m/s of speed.
inline constexpr double kEndPositionTolerance_m_per_m = 1e-6;
inline constexpr double kEndVelocityTolerance_mps_per_mps = 1e-6;

inline double sign(double x) { return x < 0 ? -1.0 : 1.0; }

inline void append(Profile1D& prof, double duration, double acc, double& t, double& p, double& v) {
  if (duration <= 0) return;
  prof.segments[prof.count++] = Segment1D{t, duration, p, v, acc};
  p += v * duration + 0.5 * acc * duration * duration;
  v += acc * duration;
  t += duration;
}

inline const Segment1D* segmentAt(const Profile1D& prof, double t) {
  for (std::size_t i = 0; i < prof.count; ++i) {
    const Segment1D& s = prof.segments[i];
    if (t < s.t_start + s.duration) return &s;
  }
  return nullptr;
}

// The time-optimal profile as numbers, before any segment is built: one source for planMotion1D
// and motionTime1D (which the 2D synchronisation calls many times and needs no segments).
struct BangBang1D {
  Profile1DShape shape = Profile1DShape::kAtTarget;
  double brake = 0;   // over-speed brake duration [s]
  double v_start = 0; // velocity after the brake [m/s]
  double p_start = 0; // position after the brake [m]
  double vp = 0;      // peak velocity [m/s]
  double ramp_up = 0; // v_start → vp [s]
  double cruise = 0;  // at vp [s]
  double ramp_down = 0;  // vp → v_target [s]
  double time = 0;    // total [s]
};

inline BangBang1D solveBangBang(double p0, double v0, double p_target, double v_target,
                                       const MotionLimits1D& limits) {
  BangBang1D b;
  const double a = limits.a_max;
  const double v_max = limits.v_max;
  if (p0 == p_target && v0 == v_target) {
    b.vp = v0;
    return b;
  }
  if (std::abs(v_target) > v_max || a <= 0 || v_max <= 0) {
    b.shape = Profile1DShape::kUnreachable;
    b.time = std::numeric_limits<double>::infinity();
    return b;
  }
  double p = p0, v = v0;
  // Case: over-speed start. Brake at a_max to ±v_max before anything else.
  if (std::abs(v) > v_max) {
    b.brake = (std::abs(v) - v_max) / a;
    p += 0.5 * (v + sign(v) * v_max) * b.brake;
    v = sign(v) * v_max;
  }
  b.v_start = v;
  b.p_start = p;
  const double d = p_target - p;
  // Distance covered by changing v → v_target directly at full acceleration.
  const double d_direct = 0.5 * (v + v_target) * std::abs(v_target - v) / a;
  // s = +1: the peak velocity lies above both v and v_target (travel further than d_direct);
  // s = −1: below both. Distance for peak vp: D = s(2vp² − v² − v_target²)/(2a).
  const double s = d >= d_direct ? 1.0 : -1.0;
  double vp = s * std::sqrt(std::max(0.0, 0.5 * (v * v + v_target * v_target + 2.0 * a * s * d)));
  if (std::abs(vp) > v_max) {
    // Case: trapezoid. Peak capped; the rest of the distance is covered at ±v_max.
    vp = s * v_max;
    const double d_ramps = s * (2.0 * vp * vp - v * v - v_target * v_target) / (2.0 * a);
    b.cruise = std::max(0.0, (d - d_ramps) / vp);
    b.shape = Profile1DShape::kTrapezoid;
  } else {
    // Case: triangle (includes the single-ramp case where vp equals v or v_target).
    b.shape = Profile1DShape::kTriangle;
  }
  b.vp = vp;
  b.ramp_up = std::abs(vp - v) / a;
  b.ramp_down = std::abs(v_target - vp) / a;
  b.time = b.brake + b.ramp_up + b.cruise + b.ramp_down;
  return b;
}


// The distances a timed profile can cover in `duration` from velocity v0 (|v0| ≤ v_max) to
// v_target: the cruise velocity ranges over [vc_lo, vc_hi] (ramps at a, cruise between), and the
// distance grows with it. Empty (lo > hi) when the ramps alone take longer than the duration.
struct TimedDistanceRange {
  double vc_lo = 0, vc_hi = 0;  // [m/s]
  double lo = 0, hi = 0;        // [m]
};

// Distance covered with cruise velocity vc: ramps v0 → vc and vc → v_target at a, cruise between.
inline double timedDistance(double v0, double v_target, double a, double duration, double vc, double& t1,
                                   double& tc, double& t3) {
  t1 = std::abs(vc - v0) / a;
  t3 = std::abs(v_target - vc) / a;
  tc = std::max(0.0, duration - t1 - t3);
  return 0.5 * (v0 + vc) * t1 + vc * tc + 0.5 * (vc + v_target) * t3;
}

inline TimedDistanceRange timedDistanceRange(double v0, double v_target, double a, double v_max,
                                                    double duration) {
  TimedDistanceRange r;
  r.vc_lo = std::max(-v_max, 0.5 * (v0 + v_target - a * duration));
  r.vc_hi = std::min(v_max, 0.5 * (v0 + v_target + a * duration));
  // (With a rounding allowance: at duration = |v_target − v0|/a itself the range is one point.)
  if (std::abs(v_target - v0) > a * duration + 1e-12 * (1.0 + std::abs(v_target - v0))) {
    r.lo = std::numeric_limits<double>::infinity();
    r.hi = -r.lo;
    return r;
  }
  double t1, tc, t3;
  r.lo = timedDistance(v0, v_target, a, duration, r.vc_lo, t1, tc, t3);
  r.hi = timedDistance(v0, v_target, a, duration, r.vc_hi, t1, tc, t3);
  return r;
}

// The longest duration at which the farthest a timed profile goes, `hi`, is still short of d
// (d > hi at `duration`): hi(D) is convex in D (its slope is vc_hi(D), which grows), so the
// durations short of d form one interval and this is its right end, in closed form: on the
// triangle branch hi = (2vc² − v0² − vt²)/(2a) with vc = (v0 + vt + aD)/2; past vc = v_max, hi
// grows at v_max. ∞ when v_max = 0.
inline double endOfShortfall(double v0, double v_target, double a, double v_max, double d) {
  const double q = 0.5 * (v0 * v0 + v_target * v_target + 2.0 * a * d);
  const double vc = std::sqrt(std::max(0.0, q));
  if (vc <= v_max) return (2.0 * vc - v0 - v_target) / a;
  if (v_max <= 0) return std::numeric_limits<double>::infinity();
  const double d_cap = (2.0 * v_max * v_max - v0 * v0 - v_target * v_target) / (2.0 * a);
  return (2.0 * v_max - v0 - v_target) / a + (d - d_cap) / v_max;
}

}  // namespace detail_1d

inline double motionTime1D(double p0, double v0, double p_target, double v_target,
                                  const MotionLimits1D& limits) {
  return detail_1d::solveBangBang(p0, v0, p_target, v_target, limits).time;
}

inline Profile1D planMotion1D(double p0, double v0, double p_target, double v_target,
                                     const MotionLimits1D& limits) {
  using namespace detail_1d;
  SSL_DEMAND(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(p_target) && std::isfinite(v_target));
  SSL_DEMAND(limits.v_max >= 0 && limits.a_max >= 0);
  const BangBang1D b = solveBangBang(p0, v0, p_target, v_target, limits);
  Profile1D prof;
  prof.p_end = p_target;
  prof.v_end = v_target;
  prof.shape = b.shape;
  prof.peak_velocity = b.vp;
  prof.time = b.time;
  if (b.shape == Profile1DShape::kAtTarget || b.shape == Profile1DShape::kUnreachable) {
    return prof;
  }
  const double a = limits.a_max;
  double t = 0, p = p0, v = v0;
  if (b.brake > 0) {
    prof.braked_from_over_speed = true;
    append(prof, b.brake, -sign(v0) * a, t, p, v);
    v = b.v_start;  // exact, against rounding in the update
  }
  append(prof, b.ramp_up, sign(b.vp - v) * a, t, p, v);
  append(prof, b.cruise, 0.0, t, p, v);
  append(prof, b.ramp_down, sign(v_target - b.vp) * a, t, p, v);

  // Integrated end state must match the target (scaled by the size of the motion).
  const double scale_p = 1.0 + std::abs(p0) + std::abs(p_target) + (std::abs(v0) + limits.v_max) * t;
  const double scale_v = 1.0 + std::abs(v0) + limits.v_max;
  SSL_DEMAND(std::abs(p - p_target) <= kEndPositionTolerance_m_per_m * scale_p);
  SSL_DEMAND(std::abs(v - v_target) <= kEndVelocityTolerance_mps_per_mps * scale_v);
  return prof;
}

inline Profile1D planMotion1DTimed(double p0, double v0, double p_target, double v_target,
                                          const MotionLimits1D& limits, double duration) {
  using namespace detail_1d;
  SSL_DEMAND(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(p_target) && std::isfinite(v_target));
  SSL_DEMAND(limits.v_max >= 0 && limits.a_max >= 0 && duration >= 0);
  Profile1D prof;
  prof.p_end = p_target;
  prof.v_end = v_target;
  prof.shape = Profile1DShape::kUnreachable;
  prof.time = std::numeric_limits<double>::infinity();
  const double a = limits.a_max;
  const double v_max = limits.v_max;
  if (p0 == p_target && v0 == 0 && v_target == 0) {
    // Case: at rest on the target. Hold it (whatever the limits, zero included).
    prof.shape = Profile1DShape::kAtTarget;
    prof.time = duration;
    return prof;
  }
  if (a <= 0 || std::abs(v_target) > v_max) {
    return prof;
  }
  double t = 0, p = p0, v = v0;
  // Case: over-speed start. Brake at a_max to ±v_max first, as planMotion1D does.
  if (std::abs(v) > v_max) {
    prof.braked_from_over_speed = true;
    append(prof, (std::abs(v) - v_max) / a, -sign(v) * a, t, p, v);
    v = sign(v) * v_max;
    if (t > duration) {
      prof.count = 0;
      return prof;
    }
    duration -= t;
    p0 = p;
    v0 = v;
  }
  const double d = p_target - p0;
  const TimedDistanceRange range = timedDistanceRange(v0, v_target, a, v_max, duration);
  const double tol = kEndPositionTolerance_m_per_m * (1.0 + std::abs(d));
  if (d < range.lo - tol || d > range.hi + tol) {
    prof.count = 0;
    return prof;
  }
  const double vc_lo = range.vc_lo, vc_hi = range.vc_hi;
  double t1, tc, t3;
  auto distance = [&](double vc, double& t1_, double& tc_, double& t3_) {
    return timedDistance(v0, v_target, a, duration, vc, t1_, tc_, t3_);
  };
  // D(vc) is continuous and non-decreasing: quadratic below min(v0, v_target) (both ramps come up
  // to the cruise... down to it), linear between, quadratic above. Solve the piece that holds d.
  const double m = std::min(v0, v_target), M = std::max(v0, v_target);
  const double sum = v0 + v_target, sq = 0.5 * (v0 * v0 + v_target * v_target) / a;
  const double vc_m = std::clamp(m, vc_lo, vc_hi), vc_M = std::clamp(M, vc_lo, vc_hi);
  const double d_m = distance(vc_m, t1, tc, t3), d_M = distance(vc_M, t1, tc, t3);
  double vc;
  if (d <= d_m) {
    // Case: cruise below both: D = vc²/a + vc(T − (v0+vt)/a) + (v0²+vt²)/(2a).
    const double b = duration - sum / a;
    const double disc = std::max(0.0, b * b - 4.0 * (sq - d) / a);
    vc = 0.5 * a * (-b + std::sqrt(disc));  // the root that grows with d
    vc = std::clamp(vc, vc_lo, vc_m);
  } else if (d >= d_M) {
    // Case: cruise above both: D = −vc²/a + vc(T + (v0+vt)/a) − (v0²+vt²)/(2a).
    const double b = duration + sum / a;
    const double disc = std::max(0.0, b * b - 4.0 * (d + sq) / a);
    vc = 0.5 * a * (b - std::sqrt(disc));  // the root below the parabola's peak
    vc = std::clamp(vc, vc_M, vc_hi);
  } else {
    // Case: cruise between: D linear in vc.
    vc = d_M > d_m ? vc_m + (d - d_m) / (d_M - d_m) * (vc_M - vc_m) : vc_m;
  }
  distance(vc, t1, tc, t3);
  append(prof, t1, vc >= v0 ? a : -a, t, p, v);
  append(prof, tc, 0.0, t, p, v);
  append(prof, t3, v_target >= vc ? a : -a, t, p, v);
  prof.time = t;
  prof.peak_velocity = vc;
  prof.shape = tc > 0 ? Profile1DShape::kTrapezoid : Profile1DShape::kTriangle;
  // Accept the closed form only if it integrates back onto the target.
  const double scale_p = 1.0 + std::abs(p0) + std::abs(p_target) + v_max * t;
  if (std::abs(p - p_target) > kEndPositionTolerance_m_per_m * scale_p ||
      std::abs(v - v_target) > kEndVelocityTolerance_mps_per_mps * (1.0 + v_max)) {
    Profile1D none;
    none.p_end = p_target;
    none.v_end = v_target;
    none.shape = Profile1DShape::kUnreachable;
    none.time = std::numeric_limits<double>::infinity();
    return none;
  }
  return prof;
}

inline double firstTimedArrival1D(double p0, double v0, double p_target, double v_target,
                                        const MotionLimits1D& limits, double not_before) {
  using namespace detail_1d;
  SSL_DEMAND(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(p_target) && std::isfinite(v_target));
  SSL_DEMAND(limits.v_max >= 0 && limits.a_max >= 0 && not_before >= 0);
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double a = limits.a_max;
  const double v_max = limits.v_max;
  if (p0 == p_target && v0 == 0 && v_target == 0) return not_before;  // holds the target
  if (a <= 0 || std::abs(v_target) > v_max) return kNever;
  // Case: over-speed start. The brake to ±v_max comes first, as in planMotion1DTimed.
  double brake = 0;
  if (std::abs(v0) > v_max) {
    brake = (std::abs(v0) - v_max) / a;
    p0 += 0.5 * (v0 + sign(v0) * v_max) * brake;
    v0 = sign(v0) * v_max;
  }
  const double d = p_target - p0;
  // The velocity change alone takes |v_target − v0|/a.
  const double duration = std::max(not_before - brake, std::abs(v_target - v0) / a);
  const TimedDistanceRange range = timedDistanceRange(v0, v_target, a, v_max, duration);
  const double tol = kEndPositionTolerance_m_per_m * (1.0 + std::abs(d));
  double fits = duration;
  if (d > range.hi + tol) {
    fits = std::max(duration, endOfShortfall(v0, v_target, a, v_max, d));
  } else if (d < range.lo - tol) {
    // The mirror image: too far along already, the axis must turn and come back.
    fits = std::max(duration, endOfShortfall(-v0, -v_target, a, v_max, -d));
  }
  return brake + fits;
}

inline double positionAt(const Profile1D& prof, double t) {
  if (prof.count == 0) {
    return prof.p_end + prof.v_end * std::max(0.0, t - prof.time);
  }
  if (t <= 0) return prof.segments[0].p_start;
  if (const Segment1D* s = detail_1d::segmentAt(prof, t)) {
    const double dt = t - s->t_start;
    return s->p_start + s->v_start * dt + 0.5 * s->acc * dt * dt;
  }
  return prof.p_end + prof.v_end * (t - prof.time);
}

inline double velocityAt(const Profile1D& prof, double t) {
  if (prof.count == 0) return prof.v_end;
  if (t <= 0) return prof.segments[0].v_start;
  if (const Segment1D* s = detail_1d::segmentAt(prof, t)) {
    return s->v_start + s->acc * (t - s->t_start);
  }
  return prof.v_end;
}


// The 2D motion of commit 5031742.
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
  return {reference_2d::motionTime1D(p0.x(), v0.x(), pt.x(), vt.x(), shareLimits(robot, k.x)),
          reference_2d::motionTime1D(p0.y(), v0.y(), pt.y(), vt.y(), shareLimits(robot, k.y))};
}

// Whether split u keeps the combined speed within v_max (+1e-9) until the slower axis arrives.
// Both axes are piecewise linear in v, so |v|² is convex between segment ends: checking those is
// exact. A split where no axis starts over its speed limit always passes (checked first, cheaply).
inline bool keepsSpeedLimit(double u, const Vec2& p0, const Vec2& v0, const Vec2& pt, const Vec2& vt,
                                   const RobotParams& robot) {
  const SplitShares k = splitShares(u);
  if (std::abs(v0.x()) <= robot.v_max * k.x && std::abs(v0.y()) <= robot.v_max * k.y) return true;
  const Profile1D x = reference_2d::planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), shareLimits(robot, k.x));
  const Profile1D y = reference_2d::planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), shareLimits(robot, k.y));
  const double t_end = std::max(x.time, y.time);
  if (!std::isfinite(t_end)) return false;
  auto within = [&](double t) { return std::hypot(reference_2d::velocityAt(x, t), reference_2d::velocityAt(y, t)) <= robot.v_max + 1e-9; };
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
    const double tx = times.x == t_fit ? t_fit : reference_2d::firstTimedArrival1D(p0.x(), v0.x(), pt.x(), vt.x(), limits_x, t_fit);
    const double ty = times.y == t_fit ? t_fit : reference_2d::firstTimedArrival1D(p0.y(), v0.y(), pt.y(), vt.y(), limits_y, t_fit);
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
  out.x = reference_2d::planMotion1D(p0.x(), v0.x(), pt.x(), vt.x(), limits_x);
  out.y = reference_2d::planMotion1D(p0.y(), v0.y(), pt.y(), vt.y(), limits_y);
  out.alpha = 2.0 * std::atan(u);
  out.time = times.slower();
  out.synchronized = std::abs(times.x - times.y) <= kSyncTolerance_s;
  if (!out.synchronized && std::isfinite(t_common)) {
    // Stretch the axes to the common time: within its split limits, each arrives at exactly then.
    const Profile1D best_x = out.x, best_y = out.y;
    auto fitAxes = [&](double duration, Profile1D& x, Profile1D& y) {
      x = best_x.time == duration ? best_x : reference_2d::planMotion1DTimed(p0.x(), v0.x(), pt.x(), vt.x(), limits_x, duration);
      y = best_y.time == duration ? best_y : reference_2d::planMotion1DTimed(p0.y(), v0.y(), pt.y(), vt.y(), limits_y, duration);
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
  return std::max(reference_2d::motionTime1D(p_robot_F.x(), v_robot_F.x(), p_target_F.x(), v_target_F.x(), full),
                  reference_2d::motionTime1D(p_robot_F.y(), v_robot_F.y(), p_target_F.y(), v_target_F.y(), full));
}

}  // namespace ssl::reference_2d
