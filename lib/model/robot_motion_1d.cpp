#include "model/robot_motion_1d.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace ssl {
namespace {

// Forward integration of the profile must land on the target within these (habit: accept a closed
// form only after integrating it back). Relative: per metre of the motion's extent, per m/s of speed.
constexpr double kEndPositionTolerance_m_per_m = 1e-6;
constexpr double kEndVelocityTolerance_mps_per_mps = 1e-6;

double sign(double x) { return x < 0 ? -1.0 : 1.0; }

void append(Profile1D& prof, double duration, double acc, double& t, double& p, double& v) {
  if (duration <= 0) return;
  prof.segments[prof.count++] = Segment1D{t, duration, p, v, acc};
  p += v * duration + 0.5 * acc * duration * duration;
  v += acc * duration;
  t += duration;
}

const Segment1D* segmentAt(const Profile1D& prof, double t) {
  for (std::size_t i = 0; i < prof.count; ++i) {
    const Segment1D& s = prof.segments[i];
    if (t < s.t_start + s.duration) return &s;
  }
  return nullptr;
}

}  // namespace

Profile1D planMotion1D(double p0, double v0, double p_target, double v_target, const MotionLimits1D& limits) {
  SSL_DEMAND(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(p_target) && std::isfinite(v_target));
  SSL_DEMAND(limits.v_max >= 0 && limits.a_max >= 0);
  Profile1D prof;
  prof.p_end = p_target;
  prof.v_end = v_target;
  const double a = limits.a_max;
  const double v_max = limits.v_max;

  if (p0 == p_target && v0 == v_target) {
    prof.shape = Profile1DShape::kAtTarget;
    prof.peak_velocity = v0;
    return prof;
  }
  if (std::abs(v_target) > v_max || a <= 0 || v_max <= 0) {
    prof.shape = Profile1DShape::kUnreachable;
    prof.time = std::numeric_limits<double>::infinity();
    return prof;
  }

  double t = 0, p = p0, v = v0;
  // Case: over-speed start. Brake at a_max to ±v_max before anything else.
  if (std::abs(v) > v_max) {
    prof.braked_from_over_speed = true;
    append(prof, (std::abs(v) - v_max) / a, -sign(v) * a, t, p, v);
    v = sign(v) * v_max;  // exact, against rounding in the update
  }

  const double d = p_target - p;
  // Distance covered by changing v → v_target directly at full acceleration.
  const double d_direct = 0.5 * (v + v_target) * std::abs(v_target - v) / a;
  // s = +1: the peak velocity lies above both v and v_target (travel further than d_direct);
  // s = −1: below both. Distance for peak vp: D = s(2vp² − v² − v_target²)/(2a).
  const double s = d >= d_direct ? 1.0 : -1.0;
  double vp = s * std::sqrt(std::max(0.0, 0.5 * (v * v + v_target * v_target + 2.0 * a * s * d)));
  double cruise = 0.0;
  if (std::abs(vp) > v_max) {
    // Case: trapezoid. Peak capped; the rest of the distance is covered at ±v_max.
    vp = s * v_max;
    const double d_ramps = s * (2.0 * vp * vp - v * v - v_target * v_target) / (2.0 * a);
    cruise = std::max(0.0, (d - d_ramps) / vp);
    prof.shape = Profile1DShape::kTrapezoid;
  } else {
    // Case: triangle (includes the single-ramp case where vp equals v or v_target).
    prof.shape = Profile1DShape::kTriangle;
  }
  prof.peak_velocity = vp;
  append(prof, std::abs(vp - v) / a, sign(vp - v) * a, t, p, v);
  append(prof, cruise, 0.0, t, p, v);
  append(prof, std::abs(v_target - vp) / a, sign(v_target - vp) * a, t, p, v);
  prof.time = t;

  // Integrated end state must match the target (scaled by the size of the motion).
  const double scale_p = 1.0 + std::abs(p0) + std::abs(p_target) + (std::abs(v0) + v_max) * t;
  const double scale_v = 1.0 + std::abs(v0) + v_max;
  SSL_DEMAND(std::abs(p - p_target) <= kEndPositionTolerance_m_per_m * scale_p);
  SSL_DEMAND(std::abs(v - v_target) <= kEndVelocityTolerance_mps_per_mps * scale_v);
  return prof;
}

Profile1D planMotion1DTimed(double p0, double v0, double p_target, double v_target, const MotionLimits1D& limits,
                            double duration) {
  SSL_DEMAND(std::isfinite(p0) && std::isfinite(v0) && std::isfinite(p_target) && std::isfinite(v_target));
  SSL_DEMAND(limits.v_max >= 0 && limits.a_max >= 0 && duration >= 0);
  Profile1D prof;
  prof.p_end = p_target;
  prof.v_end = v_target;
  prof.shape = Profile1DShape::kUnreachable;
  prof.time = std::numeric_limits<double>::infinity();
  const double a = limits.a_max;
  const double v_max = limits.v_max;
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
  if (std::abs(v_target - v0) > a * duration) {
    prof.count = 0;
    return prof;
  }
  // Distance covered with cruise velocity vc: ramps v0 → vc and vc → v_target at a, cruise between.
  auto distance = [&](double vc, double& t1, double& tc, double& t3) {
    t1 = std::abs(vc - v0) / a;
    t3 = std::abs(v_target - vc) / a;
    tc = std::max(0.0, duration - t1 - t3);
    return 0.5 * (v0 + vc) * t1 + vc * tc + 0.5 * (vc + v_target) * t3;
  };
  // The cruise velocities whose ramps fit in the duration.
  const double vc_lo = std::max(-v_max, 0.5 * (v0 + v_target - a * duration));
  const double vc_hi = std::min(v_max, 0.5 * (v0 + v_target + a * duration));
  double t1, tc, t3;
  const double d_lo = distance(vc_lo, t1, tc, t3);
  const double d_hi = distance(vc_hi, t1, tc, t3);
  const double tol = kEndPositionTolerance_m_per_m * (1.0 + std::abs(d));
  if (d < d_lo - tol || d > d_hi + tol) {
    prof.count = 0;
    return prof;
  }
  double lo = vc_lo, hi = vc_hi, vc = 0.5 * (lo + hi);
  for (int step = 0; step < 200 && hi - lo > 1e-15 * (1.0 + v_max); ++step) {
    vc = 0.5 * (lo + hi);
    if (distance(vc, t1, tc, t3) < d) {
      lo = vc;
    } else {
      hi = vc;
    }
  }
  distance(vc, t1, tc, t3);
  append(prof, t1, vc >= v0 ? a : -a, t, p, v);
  append(prof, tc, 0.0, t, p, v);
  append(prof, t3, v_target >= vc ? a : -a, t, p, v);
  prof.time = t;
  prof.peak_velocity = vc;
  prof.shape = tc > 0 ? Profile1DShape::kTrapezoid : Profile1DShape::kTriangle;
  return prof;
}

double positionAt(const Profile1D& prof, double t) {
  if (prof.count == 0) {
    return prof.p_end + prof.v_end * std::max(0.0, t - prof.time);
  }
  if (t <= 0) return prof.segments[0].p_start;
  if (const Segment1D* s = segmentAt(prof, t)) {
    const double dt = t - s->t_start;
    return s->p_start + s->v_start * dt + 0.5 * s->acc * dt * dt;
  }
  return prof.p_end + prof.v_end * (t - prof.time);
}

double velocityAt(const Profile1D& prof, double t) {
  if (prof.count == 0) return prof.v_end;
  if (t <= 0) return prof.segments[0].v_start;
  if (const Segment1D* s = segmentAt(prof, t)) {
    return s->v_start + s->acc * (t - s->t_start);
  }
  return prof.v_end;
}

double accelerationAt(const Profile1D& prof, double t) {
  if (t < 0) return 0.0;
  const Segment1D* s = segmentAt(prof, t);
  return s != nullptr ? s->acc : 0.0;
}

}  // namespace ssl
