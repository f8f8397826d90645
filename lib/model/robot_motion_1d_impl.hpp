// The definitions of robot_motion_1d.hpp's SSL_HD functions: the one source of the 1D bang-bang
// motion for the host and the CUDA device. Included by model/robot_motion_1d.hpp; include that
// header, not this one.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/error.hpp"
#include "ssltool/model/robot_motion_1d.hpp"

namespace ssl {
namespace detail::motion_1d {

// Forward integration of the profile must land on the target within these (habit: accept a closed
// form only after integrating it back). Relative: per metre of the motion's extent, per m/s of speed.
inline constexpr double kEndPositionTolerance_m_per_m = 1e-6;
inline constexpr double kEndVelocityTolerance_mps_per_mps = 1e-6;

SSL_HD inline double sign(double x) { return x < 0 ? -1.0 : 1.0; }

SSL_HD inline void append(Profile1D& prof, double duration, double acc, double& t, double& p, double& v) {
  if (duration <= 0) return;
  prof.segments[prof.count++] = Segment1D{t, duration, p, v, acc};
  p += v * duration + 0.5 * acc * duration * duration;
  v += acc * duration;
  t += duration;
}

SSL_HD inline const Segment1D* segmentAt(const Profile1D& prof, double t) {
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

// The limits of one solve with their inverses, so that the solve itself divides by nothing: the 2D
// search, which solves many splits, computes the inverses of its split limits straight from the
// split (in parallel with the limits), not from the limits.
struct SolveLimits {
  double v_max = 0, a_max = 0;  // [m/s], [m/s²]
  double inv_v = 0, inv_a = 0;  // 1/v_max [s/m], 1/a_max [s²/m]; unused where a limit is ≤ 0
};

SSL_HD inline SolveLimits solveLimits(const MotionLimits1D& limits) {
  return {limits.v_max, limits.a_max, 1.0 / limits.v_max, 1.0 / limits.a_max};
}

SSL_HD inline BangBang1D solveBangBang(double p0, double v0, double p_target, double v_target,
                                       const SolveLimits& limits) {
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
  const double inv_a = limits.inv_a;
  double p = p0, v = v0;
  // Case: over-speed start. Brake at a_max to ±v_max before anything else.
  if (std::abs(v) > v_max) {
    b.brake = (std::abs(v) - v_max) * inv_a;
    p += 0.5 * (v + sign(v) * v_max) * b.brake;
    v = sign(v) * v_max;
  }
  b.v_start = v;
  b.p_start = p;
  const double d = p_target - p;
  // Distance covered by changing v → v_target directly at full acceleration.
  const double d_direct = 0.5 * (v + v_target) * std::abs(v_target - v) * inv_a;
  // s = +1: the peak velocity lies above both v and v_target (travel further than d_direct);
  // s = −1: below both. Distance for peak vp: D = s(2vp² − v² − v_target²)/(2a).
  const double s = d >= d_direct ? 1.0 : -1.0;
  const double vp_squared = 0.5 * (v * v + v_target * v_target) + a * s * d;
  double vp;
  if (vp_squared > v_max * v_max) {
    // Case: trapezoid. Peak capped; the rest of the distance is covered at ±v_max.
    vp = s * v_max;
    const double d_ramps = s * (v_max * v_max - 0.5 * (v * v + v_target * v_target)) * inv_a;
    b.cruise = std::max(0.0, s * (d - d_ramps) * limits.inv_v);
    b.shape = Profile1DShape::kTrapezoid;
  } else {
    // Case: triangle (includes the single-ramp case where vp equals v or v_target).
    vp = s * std::sqrt(std::max(0.0, vp_squared));
    b.shape = Profile1DShape::kTriangle;
  }
  b.vp = vp;
  b.ramp_up = std::abs(vp - v) * inv_a;
  b.ramp_down = std::abs(v_target - vp) * inv_a;
  b.time = b.brake + b.ramp_up + b.cruise + b.ramp_down;
  return b;
}

SSL_HD inline BangBang1D solveBangBang(double p0, double v0, double p_target, double v_target,
                                       const MotionLimits1D& limits) {
  return solveBangBang(p0, v0, p_target, v_target, solveLimits(limits));
}


// The distances a timed profile can cover in `duration` from velocity v0 (|v0| ≤ v_max) to
// v_target: the cruise velocity ranges over [vc_lo, vc_hi] (ramps at a, cruise between), and the
// distance grows with it. Empty (lo > hi) when the ramps alone take longer than the duration.
struct TimedDistanceRange {
  double vc_lo = 0, vc_hi = 0;  // [m/s]
  double lo = 0, hi = 0;        // [m]
};

// Distance covered with cruise velocity vc: ramps v0 → vc and vc → v_target at a (given as its
// inverse, inv_a = 1/a), cruise between.
SSL_HD inline double timedDistance(double v0, double v_target, double inv_a, double duration, double vc, double& t1,
                                   double& tc, double& t3) {
  t1 = std::abs(vc - v0) * inv_a;
  t3 = std::abs(v_target - vc) * inv_a;
  tc = std::max(0.0, duration - t1 - t3);
  return 0.5 * (v0 + vc) * t1 + vc * tc + 0.5 * (vc + v_target) * t3;
}

SSL_HD inline TimedDistanceRange timedDistanceRange(double v0, double v_target, double a, double inv_a,
                                                    double v_max, double duration) {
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
  r.lo = timedDistance(v0, v_target, inv_a, duration, r.vc_lo, t1, tc, t3);
  r.hi = timedDistance(v0, v_target, inv_a, duration, r.vc_hi, t1, tc, t3);
  return r;
}

// The longest duration at which the farthest a timed profile goes, `hi`, is still short of d
// (d > hi at `duration`): hi(D) is convex in D (its slope is vc_hi(D), which grows), so the
// durations short of d form one interval and this is its right end, in closed form: on the
// triangle branch hi = (2vc² − v0² − vt²)/(2a) with vc = (v0 + vt + aD)/2; past vc = v_max, hi
// grows at v_max. ∞ when v_max = 0. `limits` carries the inverses 1/a and 1/v_max.
SSL_HD inline double endOfShortfall(double v0, double v_target, const SolveLimits& limits, double d) {
  const double a = limits.a_max, v_max = limits.v_max;
  const double q = 0.5 * (v0 * v0 + v_target * v_target + 2.0 * a * d);
  const double vc = std::sqrt(std::max(0.0, q));
  if (vc <= v_max) return (2.0 * vc - v0 - v_target) * limits.inv_a;
  if (v_max <= 0) return std::numeric_limits<double>::infinity();
  const double d_cap = (2.0 * v_max * v_max - v0 * v0 - v_target * v_target) * (0.5 * limits.inv_a);
  return (2.0 * v_max - v0 - v_target) * limits.inv_a + (d - d_cap) * limits.inv_v;
}

// planMotion1D on limits whose inverses the caller has (the 2D search's splits).
SSL_HD inline Profile1D planWith(double p0, double v0, double p_target, double v_target, const SolveLimits& limits) {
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

// firstTimedArrival1D on limits whose inverses the caller has (the 2D search's splits, which it
// calls many times): no division but the brake's.
SSL_HD inline double firstTimedArrivalWith(double p0, double v0, double p_target, double v_target,
                                           const SolveLimits& limits, double not_before) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double a = limits.a_max;
  const double v_max = limits.v_max;
  if (p0 == p_target && v0 == 0 && v_target == 0) return not_before;  // holds the target
  if (a <= 0 || std::abs(v_target) > v_max) return kNever;
  // Case: over-speed start. The brake to ±v_max comes first, as in planMotion1DTimed.
  // (Divided, not multiplied by inv_a: the 2D search compares brake + (not_before − brake) with
  // not_before, and its answers keep the rounding they had.)
  double brake = 0;
  if (std::abs(v0) > v_max) {
    brake = (std::abs(v0) - v_max) / a;
    p0 += 0.5 * (v0 + sign(v0) * v_max) * brake;
    v0 = sign(v0) * v_max;
  }
  const double d = p_target - p0;
  // The velocity change alone takes |v_target − v0|/a.
  const double duration = std::max(not_before - brake, std::abs(v_target - v0) * limits.inv_a);
  const TimedDistanceRange range = timedDistanceRange(v0, v_target, a, limits.inv_a, v_max, duration);
  const double tol = kEndPositionTolerance_m_per_m * (1.0 + std::abs(d));
  double fits = duration;
  if (d > range.hi + tol) {
    fits = std::max(duration, endOfShortfall(v0, v_target, limits, d));
  } else if (d < range.lo - tol) {
    // The mirror image: too far along already, the axis must turn and come back.
    fits = std::max(duration, endOfShortfall(-v0, -v_target, limits, -d));
  }
  return brake + fits;
}

}  // namespace detail::motion_1d

SSL_HD inline double motionTime1D(double p0, double v0, double p_target, double v_target,
                                  const MotionLimits1D& limits) {
  return detail::motion_1d::solveBangBang(p0, v0, p_target, v_target, limits).time;
}

SSL_HD inline Profile1D planMotion1D(double p0, double v0, double p_target, double v_target,
                                     const MotionLimits1D& limits) {
  return detail::motion_1d::planWith(p0, v0, p_target, v_target, detail::motion_1d::solveLimits(limits));
}

SSL_HD inline Profile1D planMotion1DTimed(double p0, double v0, double p_target, double v_target,
                                          const MotionLimits1D& limits, double duration) {
  using namespace detail::motion_1d;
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
  const double inv_a = 1.0 / a;
  const TimedDistanceRange range = timedDistanceRange(v0, v_target, a, inv_a, v_max, duration);
  const double tol = kEndPositionTolerance_m_per_m * (1.0 + std::abs(d));
  if (d < range.lo - tol || d > range.hi + tol) {
    prof.count = 0;
    return prof;
  }
  const double vc_lo = range.vc_lo, vc_hi = range.vc_hi;
  double t1, tc, t3;
  auto distance = [&](double vc, double& t1_, double& tc_, double& t3_) {
    return timedDistance(v0, v_target, inv_a, duration, vc, t1_, tc_, t3_);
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

SSL_HD inline double firstTimedArrival1D(double p0, double v0, double p_target, double v_target,
                                        const MotionLimits1D& limits, double not_before) {
  SSL_DEMAND(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(p_target) && std::isfinite(v_target));
  SSL_DEMAND(limits.v_max >= 0 && limits.a_max >= 0 && not_before >= 0);
  return detail::motion_1d::firstTimedArrivalWith(p0, v0, p_target, v_target, detail::motion_1d::solveLimits(limits),
                                                  not_before);
}

SSL_HD inline double positionAt(const Profile1D& prof, double t) {
  if (prof.count == 0) {
    return prof.p_end + prof.v_end * std::max(0.0, t - prof.time);
  }
  if (t <= 0) return prof.segments[0].p_start;
  if (const Segment1D* s = detail::motion_1d::segmentAt(prof, t)) {
    const double dt = t - s->t_start;
    return s->p_start + s->v_start * dt + 0.5 * s->acc * dt * dt;
  }
  return prof.p_end + prof.v_end * (t - prof.time);
}

SSL_HD inline double velocityAt(const Profile1D& prof, double t) {
  if (prof.count == 0) return prof.v_end;
  if (t <= 0) return prof.segments[0].v_start;
  if (const Segment1D* s = detail::motion_1d::segmentAt(prof, t)) {
    return s->v_start + s->acc * (t - s->t_start);
  }
  return prof.v_end;
}

}  // namespace ssl
