// Tests of the time-optimal 1D bang-bang profile (lib/model/robot_motion_1d.hpp): hand-computed
// cases, forward integration of the profile back to its target, and seeded property sweeps that
// check the limits, the end state and optimality against an independent brute force.
//
// Units: m, s, m/s, m/s². The sweeps' size and seed come from SSL_PROPERTY_COUNT / SSL_PROPERTY_SEED.
#include "ssltool/model/robot_motion_1d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;
using test::propertyCount;
using test::propertySeed;

struct State1D {
  double p = 0;  ///< [m]
  double v = 0;  ///< [m/s]
};

// The end state reached by chaining the segments' (duration, acc) exactly from (p0, v0), ignoring
// the segments' own p_start/v_start/t_start. `max_mismatch` gets the largest disagreement between
// the chain and what the segments store (times, positions, velocities).
State1D chainSegments(const Profile1D& prof, double p0, double v0, double& max_mismatch) {
  State1D s{p0, v0};
  double t = 0;
  max_mismatch = 0;
  for (std::size_t i = 0; i < prof.count; ++i) {
    const Segment1D& seg = prof.segments[i];
    max_mismatch = std::max({max_mismatch, std::abs(seg.t_start - t), std::abs(seg.p_start - s.p),
                             std::abs(seg.v_start - s.v)});
    s.p += s.v * seg.duration + 0.5 * seg.acc * seg.duration * seg.duration;
    s.v += seg.acc * seg.duration;
    t += seg.duration;
  }
  max_mismatch = std::max(max_mismatch, std::abs(t - prof.time));
  return s;
}

// Numerical forward integration of accelerationAt from (p0, v0) over [0, t_end] with `steps`
// steps: acceleration sampled at each step's midpoint, position by the trapezoid rule on v.
// Exact inside a segment; each switch of acceleration costs at most 2·a_max·h in v.
State1D integrateAcceleration(const Profile1D& prof, double p0, double v0, double t_end, int steps) {
  State1D s{p0, v0};
  const double h = t_end / steps;
  for (int i = 0; i < steps; ++i) {
    const double v_next = s.v + accelerationAt(prof, (i + 0.5) * h) * h;
    s.p += 0.5 * (s.v + v_next) * h;
    s.v = v_next;
  }
  return s;
}

// Checks that `prof` lands on (pt, vt) at prof.time: by positionAt/velocityAt, by chaining the
// segments exactly, and by integrating accelerationAt numerically.
void checkReachesTarget(const Profile1D& prof, double p0, double v0, double pt, double vt, double a_max) {
  const double T = prof.time;
  REQUIRE(std::isfinite(T));
  const double scale_p = 1.0 + std::abs(p0) + std::abs(pt) + (std::abs(v0) + std::abs(vt) + 4.0) * T;
  CHECK(positionAt(prof, T) == approx(pt, 1e-9 * scale_p));
  CHECK(velocityAt(prof, T) == approx(vt, 1e-9 * (1 + std::abs(v0))));
  // Just before the end: continuity into the target state (left limit).
  const double t_before = T * (1 - 1e-12);
  CHECK(positionAt(prof, t_before) == approx(pt, 1e-9 * scale_p));
  CHECK(velocityAt(prof, t_before) == approx(vt, 1e-9 * (1 + std::abs(v0)) + a_max * T * 1e-12));

  double mismatch = 0;
  const State1D chained = chainSegments(prof, p0, v0, mismatch);
  CHECK(mismatch <= 1e-9 * scale_p);
  CHECK(chained.p == approx(pt, 1e-9 * scale_p));
  CHECK(chained.v == approx(vt, 1e-9 * (1 + std::abs(v0))));

  if (T > 0) {
    constexpr int kSteps = 100000;
    const double h = T / kSteps;
    const State1D integrated = integrateAcceleration(prof, p0, v0, T, kSteps);
    const double v_tol = 4 * 2 * a_max * h;  // at most 4 switches (segment boundaries)
    CHECK(integrated.v == approx(vt, v_tol + 1e-9));
    CHECK(integrated.p == approx(pt, v_tol * T + 1e-9 * scale_p));
  }
}

// The displacements reachable in exactly T seconds from v(0) = v0 to v(T) = vt under |v'| ≤ a_max,
// |v| ≤ v_max form the interval [∫v_lo, ∫v_up] with v_up(t) = min(v_max, v0 + a t, vt + a (T − t))
// and v_lo(t) = max(−v_max, v0 − a t, vt − a (T − t)), provided a·T ≥ |vt − v0| and v_lo ≤ v_up.
// Independent of the planner; integrated by the trapezoid rule with `samples` steps. v_lo and v_up
// are piecewise linear with at most 3 kinks of slope change ≤ 2a, so the rule errs by at most
// 3·2a·h²/8 each, which goes into `tol` with a rounding allowance. @pre |v0| ≤ v_max.
struct Reachable {
  bool feasible = false;
  double lo = 0;   ///< [m]
  double hi = 0;   ///< [m]
  double tol = 0;  ///< [m]
  bool contains(double d) const { return feasible && d >= lo - tol && d <= hi + tol; }
};

Reachable reachableDisplacements(double v0, double vt, double v_max, double a_max, double T, int samples) {
  Reachable r;
  if (a_max * T < std::abs(vt - v0) - 1e-9) return r;
  const double h = T / samples;
  double lo_sum = 0, hi_sum = 0;
  for (int i = 0; i <= samples; ++i) {
    const double t = i * h;
    const double up = std::min({v_max, v0 + a_max * t, vt + a_max * (T - t)});
    const double lo = std::max({-v_max, v0 - a_max * t, vt - a_max * (T - t)});
    if (lo > up + 1e-9) return r;
    const double w = (i == 0 || i == samples) ? 0.5 : 1.0;
    lo_sum += w * lo;
    hi_sum += w * up;
  }
  r.feasible = true;
  r.lo = lo_sum * h;
  r.hi = hi_sum * h;
  r.tol = 3.0 * 2.0 * a_max * h * h / 8.0 + 1e-9 * (1.0 + v_max * T);
  return r;
}

// The first T on the grid 0, step, 2·step, … below t_limit from which the displacement d is
// reachable; +∞ when none is.
double firstFeasibleTime(double d, double v0, double vt, double v_max, double a_max, double step, double t_limit,
                         int samples) {
  for (int k = 0; k * step < t_limit; ++k) {
    if (reachableDisplacements(v0, vt, v_max, a_max, k * step, samples).contains(d)) return k * step;
  }
  return std::numeric_limits<double>::infinity();
}

// The largest |v| of the profile outside its over-speed brake, sampled at `samples` points in
// [0, 1.1·time] and at every segment's ends (where the maximum of a linear piece lies).
double maxSpeedOutsideBrake(const Profile1D& prof, int samples) {
  const double brake_end =
      prof.braked_from_over_speed ? prof.segments[0].t_start + prof.segments[0].duration : 0.0;
  double max_speed = 0;
  auto visit = [&](double t) {
    if (t >= brake_end) max_speed = std::max(max_speed, std::abs(velocityAt(prof, t)));
  };
  for (int i = 0; i <= samples; ++i) visit(1.1 * prof.time * i / samples);
  for (std::size_t i = 0; i < prof.count; ++i) {
    const Segment1D& seg = prof.segments[i];
    const double end = seg.t_start + seg.duration;
    visit(seg.t_start);
    visit(end * (1 - 1e-15));  // the left limit at the end of the segment
  }
  return max_speed;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Hand-computed cases. Unless said otherwise: v_max = 2 m/s, a_max = 1 m/s².
// ---------------------------------------------------------------------------------------------

// Rest to rest over 1 m: peak √(a·d) = 1 m/s < v_max, so a triangle of 2·√(d/a) = 2 s; halfway
// (t = 1 s) at 0.5 m with the peak speed.
TEST_CASE("1D triangle from rest to rest", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, 0.0, 1.0, 0.0, {2.0, 1.0});
  CHECK(prof.shape == Profile1DShape::kTriangle);
  CHECK_FALSE(prof.braked_from_over_speed);
  CHECK(prof.count == 2);
  CHECK(prof.time == approx(2.0, 1e-12));
  CHECK(prof.peak_velocity == approx(1.0, 1e-12));
  CHECK(positionAt(prof, 1.0) == approx(0.5, 1e-12));
  CHECK(velocityAt(prof, 1.0) == approx(1.0, 1e-12));
  CHECK(accelerationAt(prof, 0.5) == approx(1.0, 1e-12));
  CHECK(accelerationAt(prof, 1.5) == approx(-1.0, 1e-12));
  checkReachesTarget(prof, 0.0, 0.0, 1.0, 0.0, 1.0);
}

// Rest to rest over 10 m: ramps 0→2→0 take 2 s and 2 m each, the remaining 6 m are cruised at
// 2 m/s in 3 s: 7 s in all; at 2 s at 2 m, at 5 s at 8 m. Backwards (−10 m) is the mirror image.
TEST_CASE("1D trapezoid from rest to rest", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, 0.0, 10.0, 0.0, {2.0, 1.0});
  CHECK(prof.shape == Profile1DShape::kTrapezoid);
  CHECK(prof.count == 3);
  CHECK(prof.time == approx(7.0, 1e-12));
  CHECK(prof.peak_velocity == approx(2.0, 1e-12));
  CHECK(prof.segments[1].duration == approx(3.0, 1e-12));
  CHECK(positionAt(prof, 2.0) == approx(2.0, 1e-12));
  CHECK(positionAt(prof, 5.0) == approx(8.0, 1e-12));
  CHECK(velocityAt(prof, 3.5) == approx(2.0, 1e-12));
  checkReachesTarget(prof, 0.0, 0.0, 10.0, 0.0, 1.0);

  const Profile1D back = planMotion1D(3.0, 0.0, -7.0, 0.0, {2.0, 1.0});
  CHECK(back.time == approx(7.0, 1e-12));
  CHECK(back.peak_velocity == approx(-2.0, 1e-12));
  checkReachesTarget(back, 3.0, 0.0, -7.0, 0.0, 1.0);
}

// Triangle from rest over 1.5 m to 1 m/s: accelerate to vp, brake to 1: vp²/2 + (vp² − 1)/2 = 1.5
// gives vp = √2, time vp + (vp − 1) = 2√2 − 1 = 1.828427125 s.
// Trapezoid from rest over 10 m to 1 m/s: 0→2 in 2 s (2 m), 2→1 in 1 s (1.5 m), the other 6.5 m at
// 2 m/s in 3.25 s: 6.25 s.
TEST_CASE("1D reaching a nonzero target velocity", "[model][motion1d]") {
  const Profile1D tri = planMotion1D(0.0, 0.0, 1.5, 1.0, {2.0, 1.0});
  CHECK(tri.shape == Profile1DShape::kTriangle);
  CHECK(tri.time == approx(2.0 * std::sqrt(2.0) - 1.0, 1e-12));
  CHECK(tri.peak_velocity == approx(std::sqrt(2.0), 1e-12));
  checkReachesTarget(tri, 0.0, 0.0, 1.5, 1.0, 1.0);

  const Profile1D trap = planMotion1D(0.0, 0.0, 10.0, 1.0, {2.0, 1.0});
  CHECK(trap.shape == Profile1DShape::kTrapezoid);
  CHECK(trap.time == approx(6.25, 1e-12));
  CHECK(trap.segments[1].duration == approx(3.25, 1e-12));
  checkReachesTarget(trap, 0.0, 0.0, 10.0, 1.0, 1.0);
  // After the arrival it moves on with the target velocity.
  CHECK(positionAt(trap, 7.25) == approx(11.0, 1e-12));
}

// Start at −1 m/s, target 1 m ahead at rest: stop first (1 s, 0.5 m back to −0.5 m), then a triangle
// over 1.5 m: 2·√1.5 s. Total 1 + 2√1.5 = 3.449489743 s, peak √1.5 = 1.224744871 m/s.
TEST_CASE("1D reversal: start velocity pointing away from the target", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, -1.0, 1.0, 0.0, {2.0, 1.0});
  CHECK(prof.shape == Profile1DShape::kTriangle);
  CHECK(prof.time == approx(1.0 + 2.0 * std::sqrt(1.5), 1e-12));
  CHECK(prof.peak_velocity == approx(std::sqrt(1.5), 1e-12));
  CHECK(positionAt(prof, 1.0) == approx(-0.5, 1e-12));
  CHECK(velocityAt(prof, 1.0) == approx(0.0, 1e-12));
  checkReachesTarget(prof, 0.0, -1.0, 1.0, 0.0, 1.0);
}

// Start at 2 m/s, target 1 m ahead at rest: stopping needs 2²/2 = 2 m, so the robot passes the
// target, stops at 2 m after 2 s, and comes back over 1 m in a triangle of 2 s (peak −1 m/s): 4 s.
TEST_CASE("1D overshoot: too fast to stop before the target", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, 2.0, 1.0, 0.0, {2.0, 1.0});
  CHECK(prof.shape == Profile1DShape::kTriangle);
  CHECK(prof.time == approx(4.0, 1e-12));
  CHECK(prof.peak_velocity == approx(-1.0, 1e-12));
  CHECK(positionAt(prof, 2.0) == approx(2.0, 1e-12));  // passed the target by 1 m
  CHECK(positionAt(prof, 2.0) > 1.0);
  CHECK(velocityAt(prof, 3.0) == approx(-1.0, 1e-12));  // on the way back
  CHECK(positionAt(prof, 3.0) == approx(1.5, 1e-12));
  checkReachesTarget(prof, 0.0, 2.0, 1.0, 0.0, 1.0);
}

// Start at 3 m/s > v_max = 2, target 20 m ahead at rest: brake 1 s to 2 m/s (2.5 m), cruise, brake
// 2 s to rest (2 m): cruise (20 − 2.5 − 2)/2 = 7.75 s; total 1 + 7.75 + 2 = 10.75 s.
TEST_CASE("1D over-speed start brakes to v_max first", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, 3.0, 20.0, 0.0, {2.0, 1.0});
  CHECK(prof.braked_from_over_speed);
  CHECK(prof.shape == Profile1DShape::kTrapezoid);
  CHECK(prof.count == 3);
  CHECK(prof.segments[0].duration == approx(1.0, 1e-12));
  CHECK(prof.segments[0].acc == approx(-1.0, 1e-12));
  CHECK(prof.segments[1].duration == approx(7.75, 1e-12));
  CHECK(prof.time == approx(10.75, 1e-12));
  CHECK(positionAt(prof, 1.0) == approx(2.5, 1e-12));
  CHECK(velocityAt(prof, 1.0) == approx(2.0, 1e-12));
  checkReachesTarget(prof, 0.0, 3.0, 20.0, 0.0, 1.0);

  // Mirrored: −3 m/s towards a target 20 m behind.
  const Profile1D mirrored = planMotion1D(0.0, -3.0, -20.0, 0.0, {2.0, 1.0});
  CHECK(mirrored.braked_from_over_speed);
  CHECK(mirrored.time == approx(10.75, 1e-12));
  checkReachesTarget(mirrored, 0.0, -3.0, -20.0, 0.0, 1.0);
}

TEST_CASE("1D already at the target takes no time", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(1.5, 0.5, 1.5, 0.5, {2.0, 1.0});
  CHECK(prof.shape == Profile1DShape::kAtTarget);
  CHECK(prof.count == 0);
  CHECK(prof.time == 0.0);
  CHECK(positionAt(prof, 0.0) == approx(1.5, 1e-12));
  CHECK(positionAt(prof, 2.0) == approx(2.5, 1e-12));  // moves on at 0.5 m/s
  CHECK(velocityAt(prof, 2.0) == approx(0.5, 1e-12));
  CHECK(accelerationAt(prof, 1.0) == approx(0.0, 1e-12));

  const Profile1D rest = planMotion1D(-2.0, 0.0, -2.0, 0.0, {0.0, 0.0});  // even with zero limits
  CHECK(rest.shape == Profile1DShape::kAtTarget);
  CHECK(rest.time == 0.0);
}

TEST_CASE("1D target velocity above v_max is unreachable", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, 0.0, 1.0, 3.0, {2.0, 1.0});
  CHECK(prof.shape == Profile1DShape::kUnreachable);
  CHECK(std::isinf(prof.time));
  CHECK(prof.time > 0);
  CHECK(planMotion1D(0.0, 0.0, 1.0, -2.0 - 1e-9, {2.0, 1.0}).shape == Profile1DShape::kUnreachable);
  // Exactly v_max is reachable.
  CHECK(std::isfinite(planMotion1D(0.0, 0.0, 1.0, 2.0, {2.0, 1.0}).time));
  // Zero limits cannot move anywhere.
  CHECK(std::isinf(planMotion1D(0.0, 0.0, 1.0, 0.0, {0.0, 0.0}).time));
}

// From rest to 1 m/s ending where it started: back up to −u, then speed up to 1 m/s:
// −u²/2 + (1 − u²)/2 = 0 gives u = √½; time u + (1 + u) = 1 + √2 = 2.414213562 s; the turning point
// is −u²/2 = −0.25 m at t = u.
// From 1 m/s to −1 m/s in place: a single 2 s ramp, at 1 s at 0.5 m and at rest.
TEST_CASE("1D zero distance with a velocity change", "[model][motion1d]") {
  const Profile1D prof = planMotion1D(0.0, 0.0, 0.0, 1.0, {2.0, 1.0});
  CHECK(prof.time == approx(1.0 + std::sqrt(2.0), 1e-12));
  CHECK(prof.peak_velocity == approx(-std::sqrt(0.5), 1e-12));
  CHECK(positionAt(prof, std::sqrt(0.5)) == approx(-0.25, 1e-12));
  checkReachesTarget(prof, 0.0, 0.0, 0.0, 1.0, 1.0);

  const Profile1D flip = planMotion1D(0.0, 1.0, 0.0, -1.0, {2.0, 1.0});
  CHECK(flip.count == 1);
  CHECK(flip.time == approx(2.0, 1e-12));
  CHECK(positionAt(flip, 1.0) == approx(0.5, 1e-12));
  CHECK(velocityAt(flip, 1.0) == approx(0.0, 1e-12));
  checkReachesTarget(flip, 0.0, 1.0, 0.0, -1.0, 1.0);
}

// ---------------------------------------------------------------------------------------------
// Properties over seeded random inputs (positions ±6 m, speeds ±3 m/s, v_max ∈ [1, 4] m/s,
// a_max ∈ [1, 6] m/s²). Every 8th input has a special form (zero distance, no velocity change,
// target speed = v_max, start speed = v_max, a start that stops exactly on the target).
// ---------------------------------------------------------------------------------------------

namespace {

struct Case1D {
  double p0 = 0, v0 = 0, pt = 0, vt = 0;  ///< [m], [m/s]
  MotionLimits1D limits;
};

Case1D randomCase(std::mt19937_64& rng, std::uint64_t i) {
  std::uniform_real_distribution<double> pos(-6.0, 6.0), vel(-3.0, 3.0), vmax(1.0, 4.0), amax(1.0, 6.0);
  Case1D c;
  c.limits = {vmax(rng), amax(rng)};
  c.p0 = pos(rng);
  c.pt = pos(rng);
  c.v0 = vel(rng);
  const double vt_bound = std::min(3.0, c.limits.v_max);
  c.vt = std::uniform_real_distribution<double>(-vt_bound, vt_bound)(rng);
  switch (i % 8) {
    case 0: c.pt = c.p0; break;
    case 1: c.vt = std::clamp(c.v0, -vt_bound, vt_bound); break;
    case 2: c.vt = c.vt < 0 ? -c.limits.v_max : c.limits.v_max; break;
    case 3: c.v0 = c.v0 < 0 ? -c.limits.v_max : c.limits.v_max; break;
    case 4:  // brakes exactly onto the target at rest
      c.vt = 0;
      c.pt = c.p0 + c.v0 * std::abs(c.v0) / (2 * c.limits.a_max);
      break;
    default: break;
  }
  return c;
}

}  // namespace

TEST_CASE("1D target velocity above v_max is unreachable over random inputs", "[model][motion1d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), vel(-3.0, 3.0), vmax(1.0, 4.0), amax(1.0, 6.0);
  for (std::uint64_t i = 0; i < count; ++i) {
    const double p0 = pos(rng), pt = pos(rng), v0 = vel(rng), vt = vel(rng);
    const MotionLimits1D limits{vmax(rng), amax(rng)};
    CAPTURE(i, p0, v0, pt, vt, limits.v_max, limits.a_max);
    const Profile1D prof = planMotion1D(p0, v0, pt, vt, limits);
    REQUIRE((prof.shape == Profile1DShape::kUnreachable) == (std::abs(vt) > limits.v_max));
    REQUIRE(std::isinf(prof.time) == (std::abs(vt) > limits.v_max));
  }
}

TEST_CASE("1D profiles stay within their limits", "[model][motion1d][property]") {
  const std::uint64_t count = propertyCount(300);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  for (std::uint64_t i = 0; i < count; ++i) {
    const Case1D c = randomCase(rng, i);
    CAPTURE(i, c.p0, c.v0, c.pt, c.vt, c.limits.v_max, c.limits.a_max);
    const Profile1D prof = planMotion1D(c.p0, c.v0, c.pt, c.vt, c.limits);
    REQUIRE(std::isfinite(prof.time));
    REQUIRE(prof.time >= 0);
    REQUIRE(prof.count <= prof.segments.size());
    REQUIRE(prof.braked_from_over_speed == (std::abs(c.v0) > c.limits.v_max));

    double max_acc = 0, min_duration = 0;
    for (std::size_t k = 0; k < prof.count; ++k) {
      max_acc = std::max(max_acc, std::abs(prof.segments[k].acc));
      min_duration = std::min(min_duration, prof.segments[k].duration);
    }
    CAPTURE(max_acc, min_duration);
    REQUIRE(max_acc <= c.limits.a_max + 1e-9);
    REQUIRE(min_duration >= 0);

    const double max_speed = maxSpeedOutsideBrake(prof, 1000);
    CAPTURE(max_speed);
    REQUIRE(max_speed <= c.limits.v_max + 1e-9);
    if (prof.braked_from_over_speed) {
      // The brake only slows down: from |v0| to v_max, never faster than the start.
      const Segment1D& brake = prof.segments[0];
      REQUIRE(brake.acc * c.v0 < 0);
      REQUIRE(std::abs(brake.v_start + brake.acc * brake.duration) == approx(c.limits.v_max, 1e-9));
    }
  }
}

TEST_CASE("1D profiles reach the target state at the reported time", "[model][motion1d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  for (std::uint64_t i = 0; i < count; ++i) {
    const Case1D c = randomCase(rng, i);
    CAPTURE(i, c.p0, c.v0, c.pt, c.vt, c.limits.v_max, c.limits.a_max);
    const Profile1D prof = planMotion1D(c.p0, c.v0, c.pt, c.vt, c.limits);
    CAPTURE(prof.time, prof.peak_velocity, prof.count);
    checkReachesTarget(prof, c.p0, c.v0, c.pt, c.vt, c.limits.a_max);
    // The time-only entry point (used by the 2D search) agrees with the profile.
    REQUIRE(motionTime1D(c.p0, c.v0, c.pt, c.vt, c.limits) == prof.time);
  }
}

// Optimality against the independent brute force of reachableDisplacements: no trial time on a grid
// of 0.2 % of the reported time, below 99 % of it, reaches the target; the reported time does.
TEST_CASE("1D profiles are time-optimal against a brute force", "[model][motion1d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  constexpr int kSamples = 2000;  // trapezoid steps per trial time
  std::uint64_t checked = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const Case1D c = randomCase(rng, i);
    if (std::abs(c.v0) > c.limits.v_max) continue;  // the brute force assumes a start within v_max
    CAPTURE(i, c.p0, c.v0, c.pt, c.vt, c.limits.v_max, c.limits.a_max);
    const Profile1D prof = planMotion1D(c.p0, c.v0, c.pt, c.vt, c.limits);
    const double T = prof.time;
    const double d = c.pt - c.p0;
    CAPTURE(T, d);
    REQUIRE(std::isfinite(T));

    const Reachable at_reported = reachableDisplacements(c.v0, c.vt, c.limits.v_max, c.limits.a_max, T, kSamples);
    CAPTURE(at_reported.feasible, at_reported.lo, at_reported.hi, at_reported.tol);
    REQUIRE(at_reported.contains(d));

    if (T > 0) {
      const double t_brute = firstFeasibleTime(d, c.v0, c.vt, c.limits.v_max, c.limits.a_max, 0.002 * T,
                                               0.99 * T, kSamples);
      CAPTURE(t_brute);
      REQUIRE(t_brute >= 0.99 * T);
    }
    ++checked;
  }
  CHECK(checked >= count / 3);
}

// The brute force itself must be able to fail: a deliberately slow profile (a detour) is caught.
TEST_CASE("1D brute force detects a suboptimal time", "[model][motion1d]") {
  // Rest to rest over 1 m at v_max 2, a_max 1 takes 2 s (triangle); 2.5 s is not optimal.
  const double t_brute = firstFeasibleTime(1.0, 0.0, 0.0, 2.0, 1.0, 0.002 * 2.5, 0.99 * 2.5, 2000);
  CHECK(t_brute < 0.99 * 2.5);
  CHECK(t_brute == approx(2.0, 0.01));
  // And infeasible below the optimum: in 1.9 s the most is ∫v_up = 1.9²/4 = 0.9025 m < 1 m.
  const Reachable r = reachableDisplacements(0.0, 0.0, 2.0, 1.0, 1.9, 2000);
  CHECK(r.hi == approx(0.9025, 1e-5));
  CHECK_FALSE(r.contains(1.0));
}

}  // namespace ssl

namespace ssl {

// v0 = v_target = 1 m/s = v_max, a_max = 1 m/s², 0.5 m to go. In D seconds the axis covers at
// most D (cruising) and at least D − D²/4 (slowing to 1 − D/2 and back up), so it fits D ∈
// [0.5, 2 − √2] (0.586 s) and from 2 + √2 (3.414 s) on: the gap is where it must slow down so much
// to waste time that it overshoots, then turn and come back.
TEST_CASE("1D timed arrival: the durations that fit, with their gap", "[model][motion1d]") {
  const MotionLimits1D limits{1.0, 1.0};
  CHECK(firstTimedArrival1D(0.0, 1.0, 0.5, 1.0, limits, 0.0) == approx(0.5, 1e-12));
  CHECK(firstTimedArrival1D(0.0, 1.0, 0.5, 1.0, limits, 0.55) == approx(0.55, 1e-12));
  CHECK(firstTimedArrival1D(0.0, 1.0, 0.5, 1.0, limits, 2.0 - std::sqrt(2.0)) ==
        approx(2.0 - std::sqrt(2.0), 1e-12));
  CHECK(firstTimedArrival1D(0.0, 1.0, 0.5, 1.0, limits, 1.0) == approx(2.0 + std::sqrt(2.0), 1e-12));
  CHECK(firstTimedArrival1D(0.0, 1.0, 0.5, 1.0, limits, 5.0) == approx(5.0, 1e-12));
  CHECK(std::isinf(planMotion1DTimed(0.0, 1.0, 0.5, 1.0, limits, 1.0).time));
  for (const double duration : {0.55, 2.0 + std::sqrt(2.0), 5.0}) {
    CAPTURE(duration);
    const Profile1D prof = planMotion1DTimed(0.0, 1.0, 0.5, 1.0, limits, duration);
    CHECK(prof.time == approx(duration, 1e-12));
    checkReachesTarget(prof, 0.0, 1.0, 0.5, 1.0, 1.0);
  }
  // The mirror image (moving the other way) has the same gap.
  CHECK(firstTimedArrival1D(0.0, -1.0, -0.5, -1.0, limits, 1.0) == approx(2.0 + std::sqrt(2.0), 1e-12));
  // At rest on a target at rest, any duration fits, even with zero limits (the axis holds).
  const Profile1D hold = planMotion1DTimed(1.0, 0.0, 1.0, 0.0, {0.0, 0.0}, 3.0);
  CHECK(hold.time == 3.0);
  CHECK(positionAt(hold, 2.0) == 1.0);
  CHECK(firstTimedArrival1D(1.0, 0.0, 1.0, 0.0, {0.0, 0.0}, 3.0) == 3.0);
  CHECK(std::isinf(firstTimedArrival1D(0.0, 0.0, 1.0, 0.0, {0.0, 0.0}, 3.0)));
}

// firstTimedArrival1D against the independent reachable-displacement brute force: from a random
// not_before, the duration returned fits (the brute force reaches d then, and planMotion1DTimed
// lands on the target at exactly that time), and no earlier duration from not_before on, 100 of
// them evenly spaced, has d well inside its reachable interval. From not_before = 0 it is the
// time-optimal time. Half the inputs are of the kind that has a gap, and look just past τ.
TEST_CASE("1D timed arrival is the first duration that fits, against a brute force", "[model][motion1d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  constexpr int kSamples = 2000;
  std::uint64_t checked = 0, beyond_gap = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    Case1D c = randomCase(rng, i);
    if (i % 2 == 0) {
      // Half of them moving fast, the same way at the start and the end, with a short way to go:
      // where the gaps are. These start looking just past the time-optimal time.
      std::uniform_real_distribution<double> share(0.3, 1.0), way(0.05, 1.0);
      const double sign = c.v0 < 0 ? -1.0 : 1.0;
      c.v0 = sign * share(rng) * c.limits.v_max;
      c.vt = sign * share(rng) * c.limits.v_max;
      c.pt = c.p0 + sign * way(rng) * (c.v0 * c.v0 + c.vt * c.vt) / (2 * c.limits.a_max);
    }
    if (std::abs(c.v0) > c.limits.v_max) continue;  // the brute force assumes a start within v_max
    const double tau = motionTime1D(c.p0, c.v0, c.pt, c.vt, c.limits);
    const double not_before = i % 2 == 0 ? tau * std::uniform_real_distribution<double>(1.0, 1.5)(rng)
                                         : std::uniform_real_distribution<double>(0.0, 3.0 * tau + 1.0)(rng);
    CAPTURE(i, c.p0, c.v0, c.pt, c.vt, c.limits.v_max, c.limits.a_max, tau, not_before);
    CHECK(firstTimedArrival1D(c.p0, c.v0, c.pt, c.vt, c.limits, 0.0) == approx(tau, 1e-6 * (1 + tau)));
    const double first = firstTimedArrival1D(c.p0, c.v0, c.pt, c.vt, c.limits, not_before);
    CAPTURE(first);
    REQUIRE(std::isfinite(first));
    REQUIRE(first >= not_before);
    REQUIRE(first >= tau - 1e-6 * (1 + tau));  // the end-position tolerance lets it fit a hair early
    const double d = c.pt - c.p0;
    REQUIRE(reachableDisplacements(c.v0, c.vt, c.limits.v_max, c.limits.a_max, first, kSamples).contains(d));
    const Profile1D prof = planMotion1DTimed(c.p0, c.v0, c.pt, c.vt, c.limits, first);
    REQUIRE(prof.time == approx(first, 1e-9 * (1 + first)));
    checkReachesTarget(prof, c.p0, c.v0, c.pt, c.vt, c.limits.a_max);
    const double earliest_checked = first - 1e-3 * (1 + first);
    for (int k = 0; k < 100; ++k) {
      const double duration = not_before + (earliest_checked - not_before) * k / 100;
      if (duration >= earliest_checked) break;
      const Reachable r = reachableDisplacements(c.v0, c.vt, c.limits.v_max, c.limits.a_max, duration, kSamples);
      CAPTURE(duration, r.feasible, r.lo, r.hi);
      REQUIRE_FALSE((r.feasible && d >= r.lo + 1e-6 && d <= r.hi - 1e-6));
    }
    beyond_gap += first > not_before + 1e-9 && not_before > tau;
    ++checked;
  }
  CHECK(checked >= count / 2);
  INFO("answers past a gap: " << beyond_gap);
  CHECK(beyond_gap >= count / 20);  // the gaps are exercised
}

}  // namespace ssl
