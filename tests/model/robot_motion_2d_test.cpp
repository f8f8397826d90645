// Tests of the synchronised 2D robot motion (lib/model/robot_motion_2d.hpp): hand-computed cases,
// forward integration back to the target, and seeded property sweeps that check the combined
// limits, the end state, and that the bisection found the best split angle α.
//
// Units: m, s, m/s, m/s², rad. The sweeps' size and seed come from SSL_PROPERTY_COUNT / SSL_PROPERTY_SEED.
#include "ssltool/model/robot_motion_2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "support/property.hpp"
#include "support/random_motion_queries.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/model/robot_motion_1d.hpp"

namespace ssl {
namespace {

using test::approx;
using test::propertyCount;
using test::propertySeed;

// One robot motion query.
struct Case2D {
  Vec2 p0 = Vec2::Zero();  ///< start position [m]
  Vec2 v0 = Vec2::Zero();  ///< start velocity [m/s]
  Vec2 pt = Vec2::Zero();  ///< target position [m]
  Vec2 vt = Vec2::Zero();  ///< target velocity [m/s]
  RobotParams robot;
};

Profile2D plan(const Case2D& c) { return planMotion2D(c.p0, c.v0, c.pt, c.vt, c.robot); }

// One axis planned with the limits scaled by `share` (cos α for x, sin α for y; clamped at 0).
Profile1D axisProfile(double p0, double v0, double pt, double vt, const RobotParams& robot, double share) {
  const double k = std::max(0.0, share);
  return planMotion1D(p0, v0, pt, vt, {robot.v_max * k, robot.a_max * k});
}

// The profile of split angle `alpha`, built independently of planMotion2D from planMotion1D per axis.
Profile2D splitProfile(const Case2D& c, double alpha) {
  Profile2D prof;
  prof.x = axisProfile(c.p0.x(), c.v0.x(), c.pt.x(), c.vt.x(), c.robot, std::cos(alpha));
  prof.y = axisProfile(c.p0.y(), c.v0.y(), c.pt.y(), c.vt.y(), c.robot, std::sin(alpha));
  prof.alpha = alpha;
  prof.time = std::max(prof.x.time, prof.y.time);
  return prof;
}

// The 1D time of one axis alone with the full limits [s].
double fullLimitsTime(double p0, double v0, double pt, double vt, const RobotParams& robot) {
  return axisProfile(p0, v0, pt, vt, robot, 1.0).time;
}

// End of an axis's over-speed brake [s] (0 when it started within its split limit).
double brakeEnd(const Profile1D& axis) {
  return axis.braked_from_over_speed ? axis.segments[0].t_start + axis.segments[0].duration : 0.0;
}

// The times at which the combined speed can peak: the ends of every segment of both axes (both are
// piecewise linear in v, so |v|² is convex between them) plus 0 and the arrival time.
std::vector<double> speedCheckTimes(const Profile2D& prof) {
  std::vector<double> times{0.0, prof.time};
  for (const Profile1D* axis : {&prof.x, &prof.y}) {
    for (std::size_t k = 0; k < axis->count; ++k) {
      const Segment1D& seg = axis->segments[k];
      times.push_back(seg.t_start);
      times.push_back((seg.t_start + seg.duration) * (1 - 1e-15));  // left limit at the segment's end
    }
  }
  return times;
}

// The largest combined speed |v| over [from, time] [m/s]: exact (at the segment ends).
double maxSpeedFrom(const Profile2D& prof, double from) {
  double max_speed = 0;
  for (const double t : speedCheckTimes(prof)) {
    if (t >= from && t <= prof.time) max_speed = std::max(max_speed, velocityAt(prof, t).norm());
  }
  return max_speed;
}

// Brute force over the split: `samples` evenly spaced α ∈ [0, π/2], each planned per axis. A split
// keeps the limits when its combined speed stays within v_max (+1e-9) all the way (the combined
// acceleration always does: |a_x| ≤ a_max·cos α, |a_y| ≤ a_max·sin α).
struct SplitScan {
  double best_any = std::numeric_limits<double>::infinity();            ///< min over all α [s]
  double best_within_limits = std::numeric_limits<double>::infinity();  ///< min over α keeping |v| ≤ v_max [s]
  double alpha_any = 0;                                                 ///< [rad]
  double alpha_within_limits = 0;                                       ///< [rad]
  bool anyWithinLimits() const { return std::isfinite(best_within_limits); }
};

SplitScan scanSplits(const Case2D& c, int samples) {
  SplitScan scan;
  for (int i = 0; i < samples; ++i) {
    const double alpha = 0.5 * kPi * i / (samples - 1);
    const Profile2D prof = splitProfile(c, alpha);
    if (!std::isfinite(prof.time)) continue;
    if (prof.time < scan.best_any) {
      scan.best_any = prof.time;
      scan.alpha_any = alpha;
    }
    if (prof.time < scan.best_within_limits && maxSpeedFrom(prof, 0.0) <= c.robot.v_max + 1e-9) {
      scan.best_within_limits = prof.time;
      scan.alpha_within_limits = alpha;
    }
  }
  return scan;
}

struct Norms {
  double max_speed = 0;  ///< largest |v| from `from` on [m/s]
  double max_acc = 0;    ///< largest |a| [m/s²]
  double t_speed = 0;    ///< where max_speed occurs [s]
  double t_acc = 0;      ///< where max_acc occurs [s]
};

// The largest combined speed (from time `from` on) and acceleration over [0, 1.1·time], sampled at
// `samples` points and at the ends of every segment of both axes.
Norms sampledNorms(const Profile2D& prof, int samples, double from) {
  Norms n;
  auto visit = [&](double t) {
    if (t < 0) return;
    const double acc = accelerationAt(prof, t).norm();
    if (acc > n.max_acc) {
      n.max_acc = acc;
      n.t_acc = t;
    }
    if (t >= from) {
      const double speed = velocityAt(prof, t).norm();
      if (speed > n.max_speed) {
        n.max_speed = speed;
        n.t_speed = t;
      }
    }
  };
  for (int i = 0; i <= samples; ++i) visit(1.1 * prof.time * i / samples);
  for (const double t : speedCheckTimes(prof)) visit(t);
  return n;
}

struct State2D {
  Vec2 p = Vec2::Zero();  ///< [m]
  Vec2 v = Vec2::Zero();  ///< [m/s]
};

// Numerical forward integration of accelerationAt from (p0, v0) over [0, t_end]: acceleration at
// each step's midpoint, position by the trapezoid rule on v. Exact inside segments; each switch
// of an axis's acceleration costs at most 2·a_max·h in v.
State2D integrateAcceleration(const Profile2D& prof, const Vec2& p0, const Vec2& v0, double t_end, int steps) {
  State2D s{p0, v0};
  const double h = t_end / steps;
  for (int i = 0; i < steps; ++i) {
    const Vec2 v_next = s.v + accelerationAt(prof, (i + 0.5) * h) * h;
    s.p += 0.5 * (s.v + v_next) * h;
    s.v = v_next;
  }
  return s;
}

// Checks a synchronised profile lands on (pt, vt) at its time: sampled and numerically integrated.
// The faster axis may arrive up to kSyncTolerance_s early and move on with its target velocity.
void checkReachesTarget(const Profile2D& prof, const Case2D& c) {
  const double T = prof.time;
  REQUIRE(std::isfinite(T));
  const double sync_slack_m = c.robot.v_max * kSyncTolerance_s;
  const double scale_p = 1.0 + c.p0.norm() + c.pt.norm() + (c.v0.norm() + c.robot.v_max) * T;
  CHECK((positionAt(prof, T) - c.pt).norm() == approx(0.0, sync_slack_m + 1e-9 * scale_p));
  CHECK((velocityAt(prof, T) - c.vt).norm() == approx(0.0, 1e-9 * (1 + c.v0.norm())));
  if (T > 0) {
    constexpr int kSteps = 100000;
    const double h = T / kSteps;
    const State2D end = integrateAcceleration(prof, c.p0, c.v0, T, kSteps);
    const double v_tol = 2 * 4 * 2 * c.robot.a_max * h;  // two axes, at most 4 switches each
    CHECK((end.v - c.vt).norm() == approx(0.0, v_tol + 1e-9));
    CHECK((end.p - c.pt).norm() == approx(0.0, v_tol * T + sync_slack_m + 1e-9 * scale_p));
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Hand-computed cases: v_max = 2 m/s, a_max = 1 m/s² unless said otherwise.
// ---------------------------------------------------------------------------------------------

// Rest to rest 10 m along x: y needs nothing, so α = 0 gives x the full limits and the time is the
// 1D trapezoid's: ramps 2 s + 2 s (2 m each), cruise 6 m at 2 m/s = 3 s: 7 s. y never moves.
TEST_CASE("2D pure x move takes the 1D time with the full limits", "[model][motion2d]") {
  const Case2D c{{0.0, 0.0}, {0.0, 0.0}, {10.0, 0.0}, {0.0, 0.0}, {2.0, 1.0}};
  const Profile2D prof = plan(c);
  CHECK(prof.reachable);
  CHECK(prof.alpha == approx(0.0, 1e-9));
  CHECK(prof.time == approx(7.0, 1e-9));
  CHECK(prof.time == approx(planMotion1D(0.0, 0.0, 10.0, 0.0, {2.0, 1.0}).time, 1e-9));
  CHECK(predictRobotArrivalTime(c.p0, c.v0, c.pt, c.vt, c.robot) == approx(7.0, 1e-9));
  for (const double t : {0.0, 1.0, 3.5, 6.0, 7.0}) {
    CAPTURE(t);
    CHECK(positionAt(prof, t).y() == approx(0.0, 1e-12));
  }
  CHECK(positionAt(prof, 2.0).x() == approx(2.0, 1e-9));
  checkReachesTarget(prof, c);

  // The same from an offset start, backwards along x.
  const Case2D back{{1.0, -2.0}, {0.0, 0.0}, {-9.0, -2.0}, {0.0, 0.0}, {2.0, 1.0}};
  const Profile2D back_prof = plan(back);
  CHECK(back_prof.time == approx(7.0, 1e-9));
  CHECK(back_prof.alpha == approx(0.0, 1e-9));
  checkReachesTarget(back_prof, back);
}

// Rest to rest from (0, 0) to (1, 1): symmetric, so α = π/4 and each axis gets v_max/√2 = 1.414 m/s,
// a_max/√2 = 0.7071 m/s². Triangle per axis (peak √(0.7071·1) = 0.841 < 1.414): 2·√(1/0.7071) =
// 2·2^¼ = 2.378414230 s — the 1D triangle over the diagonal √2 m at the full 1 m/s².
// From (1, −1) to (−4, 4), 5 m per axis: ramps 0→√2→0 of 2 s each and √2 m each; cruise
// (5 − 2√2)/√2 = 5/√2 − 2 s; total 2 + 5/√2 = 5.535533906 s; cruising, the combined speed is v_max.
TEST_CASE("2D diagonal symmetric move splits at pi/4", "[model][motion2d]") {
  SECTION("triangle") {
    const Case2D c{{0.0, 0.0}, {0.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {2.0, 1.0}};
    const Profile2D prof = plan(c);
    CHECK(prof.alpha == approx(kPi / 4, 1e-9));
    CHECK(prof.synchronized);
    CHECK(prof.time == approx(2.0 * std::pow(2.0, 0.25), 1e-9));
    CHECK(prof.x.time == approx(prof.y.time, kSyncTolerance_s));
    checkReachesTarget(prof, c);
  }
  SECTION("trapezoid, in another quadrant from an offset start") {
    const Case2D c{{1.0, -1.0}, {0.0, 0.0}, {-4.0, 4.0}, {0.0, 0.0}, {2.0, 1.0}};
    const Profile2D prof = plan(c);
    CHECK(prof.alpha == approx(kPi / 4, 1e-9));
    CHECK(prof.synchronized);
    CHECK(prof.time == approx(2.0 + 5.0 / std::sqrt(2.0), 1e-9));
    CHECK(velocityAt(prof, 3.0).norm() == approx(2.0, 1e-9));
    CHECK(accelerationAt(prof, 1.0).norm() == approx(1.0, 1e-9));
    checkReachesTarget(prof, c);
  }
}

// Rest to rest 3 m along y from (1.5, 0): x needs no motion at all, so no α makes the split times
// meet (x takes 0 s for every α < π/2): α = π/2, y gets the full limits, triangle 2·√3 =
// 3.464101615 s (peak √3 < 2), and x holds 1.5 m all the way (early, or stretched to y's time).
TEST_CASE("2D move where one axis needs no motion", "[model][motion2d]") {
  const Case2D c{{1.5, 0.0}, {0.0, 0.0}, {1.5, 3.0}, {0.0, 0.0}, {2.0, 1.0}};
  const Profile2D prof = plan(c);
  CHECK(prof.reachable);
  CHECK(prof.alpha == approx(kPi / 2, 1e-9));
  CHECK(prof.time == approx(2.0 * std::sqrt(3.0), 1e-9));
  CHECK(prof.time == approx(planMotion1D(0.0, 0.0, 3.0, 0.0, {2.0, 1.0}).time, 1e-9));
  CHECK(prof.y.time == approx(2.0 * std::sqrt(3.0), 1e-9));
  CHECK(prof.synchronized == (std::abs(prof.x.time - prof.y.time) <= kSyncTolerance_s));
  for (const double t : {0.0, 0.5, 1.0, 2.0, 3.0, prof.time, 5.0}) {
    CAPTURE(t);
    CHECK(positionAt(prof, t).x() == approx(1.5, 1e-12));
    CHECK(velocityAt(prof, t).x() == approx(0.0, 1e-12));
  }
  checkReachesTarget(prof, c);
}

// |v_target| = |(1.5, 1.5)| = 2.121 m/s > v_max = 2 m/s, though each component is below v_max.
TEST_CASE("2D target velocity above v_max is unreachable", "[model][motion2d]") {
  const RobotParams robot{2.0, 1.0};
  const Profile2D prof = planMotion2D(Vec2::Zero(), Vec2::Zero(), Vec2(1.0, 1.0), Vec2(1.5, 1.5), robot);
  CHECK_FALSE(prof.reachable);
  CHECK(std::isinf(prof.time));
  CHECK(std::isinf(predictRobotArrivalTime(Vec2::Zero(), Vec2::Zero(), Vec2(1.0, 1.0), Vec2(1.5, 1.5), robot)));
  // Exactly v_max along x is reachable: x only, with the full limits (α = 0).
  const Profile2D edge = planMotion2D(Vec2::Zero(), Vec2::Zero(), Vec2(1.0, 0.0), Vec2(2.0, 0.0), robot);
  CHECK(edge.reachable);
  CHECK(std::isfinite(edge.time));
}

// A robot moving sideways at 1 m/s (within v_max = 2) towards a target (6, 2) m at rest. A split
// with sin α < 1/2 leaves y over its share and braking while x speeds up: small enough α leave the
// circle |v| ≤ 2 (e.g. α = 0.2440: 2.008 m/s). The no-brake split α = π/6 (y share exactly 1 m/s)
// keeps the circle and takes, by hand, the x trapezoid over 6 m at √3 m/s, √3/2 m/s²: ramps of 2 s
// and √3 m each, cruise (6 − 2√3)/√3 s: 2 + 2√3 = 5.464101615 s. Splits between (α ≈ 0.257) keep
// the circle too and are faster (≈ 5.10 s); the planner must stay in the circle and be within 1 %
// of the best split that does.
TEST_CASE("2D start moving sideways: stays in the circle with the best such split", "[model][motion2d]") {
  const Case2D c{{0.0, 0.0}, {0.0, 1.0}, {6.0, 2.0}, {0.0, 0.0}, {2.0, 1.0}};
  const Profile2D no_brake = splitProfile(c, kPi / 6);
  CHECK(no_brake.time == approx(2.0 + 2.0 * std::sqrt(3.0), 1e-9));
  CHECK(maxSpeedFrom(no_brake, 0.0) <= 2.0 + 1e-9);
  CHECK(maxSpeedFrom(splitProfile(c, 0.2440), 0.0) > 2.0 + 1e-3);

  const Profile2D prof = plan(c);
  const SplitScan scan = scanSplits(c, 2000);
  CAPTURE(prof.time, prof.alpha, scan.best_within_limits, scan.alpha_within_limits, scan.best_any);
  CHECK(maxSpeedFrom(prof, 0.0) <= 2.0 + 1e-9);
  CHECK(scan.best_within_limits < no_brake.time - 0.3);
  CHECK(scan.best_within_limits >= 0.99 * prof.time);
  checkReachesTarget(prof, c);
}

// ---------------------------------------------------------------------------------------------
// Properties over seeded random inputs (positions ±6 m, velocity components ±3 m/s, v_max ∈ [1, 4]
// m/s, a_max ∈ [1, 6] m/s²). The target velocity is scaled into |v| ≤ v_max. Some inputs have a
// special form: no displacement, rest to rest, target at rest, one axis needing no motion.
//
// A split keeps the limits when its combined speed stays within v_max all the way. An axis that
// starts faster than its share v_max·cos α (or ·sin α) brakes at its share of a_max while the other
// axis may speed up, which can leave the circle even from a start within v_max; such splits do not
// count as the family's members for the optimality check, and the planner must not pick one when a
// split that keeps the limits exists.
//
// Starts faster than v_max (|v0| > v_max, about 40 % of the inputs) cannot keep |v| ≤ v_max: there
// the speed limit is checked outside the axes' over-speed brakes only, and optimality is not
// checked: under the 1D over-speed rule a smaller share brakes more gently and keeps the robot fast
// for longer, so those times are neither monotone in α nor bounded below by the full-limit axes.
// ---------------------------------------------------------------------------------------------

namespace {

Case2D randomCase(std::mt19937_64& rng, std::uint64_t i) {
  const test::RobotMotionQuery q = test::randomRobotMotionQuery(rng);
  Case2D c{q.p0, q.v0, q.pt, q.vt, q.robot};
  switch (i % 8) {
    case 0: c.pt = c.p0; break;
    case 1: c.v0.setZero(); c.vt.setZero(); break;
    case 2: c.vt.setZero(); break;
    case 3:  // y needs no motion
      c.pt.y() = c.p0.y();
      c.v0.y() = 0;
      c.vt.y() = 0;
      break;
    default: break;
  }
  return c;
}

}  // namespace

#define SSL_CAPTURE_CASE(c)                                                                                   \
  CAPTURE(c.p0.x(), c.p0.y(), c.v0.x(), c.v0.y(), c.pt.x(), c.pt.y(), c.vt.x(), c.vt.y(), c.robot.v_max, \
          c.robot.a_max)

TEST_CASE("2D target velocity above v_max is unreachable over random inputs", "[model][motion2d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-6.0, 6.0), vel(-3.0, 3.0), vmax(1.0, 4.0), amax(1.0, 6.0);
  for (std::uint64_t i = 0; i < count; ++i) {
    Case2D c;
    c.p0 = {pos(rng), pos(rng)};
    c.pt = {pos(rng), pos(rng)};
    c.v0 = {vel(rng), vel(rng)};
    c.vt = {vel(rng), vel(rng)};
    c.robot = {vmax(rng), amax(rng)};
    CAPTURE(i);
    SSL_CAPTURE_CASE(c);
    const Profile2D prof = plan(c);
    REQUIRE(prof.reachable == (c.vt.norm() <= c.robot.v_max));
    REQUIRE(std::isinf(prof.time) == !prof.reachable);
  }
}

// Combined norms: |a| ≤ a_max always; |v| ≤ v_max all the way for a start within v_max whenever some
// split keeps the circle (found by the brute force), else outside the axes' over-speed brakes.
TEST_CASE("2D profiles stay within the combined limits", "[model][motion2d][property]") {
  const std::uint64_t count = propertyCount(300);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  std::uint64_t strict = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const Case2D c = randomCase(rng, i);
    CAPTURE(i);
    SSL_CAPTURE_CASE(c);
    const Profile2D prof = plan(c);
    REQUIRE(prof.reachable);
    REQUIRE(std::isfinite(prof.time));
    REQUIRE(prof.alpha >= 0);
    REQUIRE(prof.alpha <= kPi / 2);

    const bool strict_case = c.v0.norm() <= c.robot.v_max && scanSplits(c, 2000).anyWithinLimits();
    strict += strict_case ? 1 : 0;
    const double from = strict_case ? 0.0 : std::max(brakeEnd(prof.x), brakeEnd(prof.y));
    const Norms n = sampledNorms(prof, 1000, from);
    CAPTURE(strict_case, prof.time, prof.alpha, n.max_speed, n.t_speed, n.max_acc, n.t_acc);
    REQUIRE(n.max_acc <= c.robot.a_max + 1e-9);
    REQUIRE(n.max_speed <= c.robot.v_max + 1e-9);
  }
  CHECK(strict >= count / 3);
}

TEST_CASE("2D profiles reach the target state at the reported time", "[model][motion2d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  std::uint64_t synchronized = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const Case2D c = randomCase(rng, i);
    CAPTURE(i);
    SSL_CAPTURE_CASE(c);
    const Profile2D prof = plan(c);
    CAPTURE(prof.time, prof.alpha, prof.x.time, prof.y.time, prof.synchronized);
    REQUIRE(prof.time == approx(std::max(prof.x.time, prof.y.time), kSyncTolerance_s));
    REQUIRE(prof.synchronized == (std::abs(prof.x.time - prof.y.time) <= kSyncTolerance_s));
    // Each axis reaches its own target at its own time, synchronised or not.
    CHECK(positionAt(prof.x, prof.x.time) == approx(c.pt.x(), 1e-9 * (1 + c.pt.norm())));
    CHECK(positionAt(prof.y, prof.y.time) == approx(c.pt.y(), 1e-9 * (1 + c.pt.norm())));
    CHECK(velocityAt(prof.x, prof.x.time) == approx(c.vt.x(), 1e-9));
    CHECK(velocityAt(prof.y, prof.y.time) == approx(c.vt.y(), 1e-9));
    if (prof.synchronized) {
      ++synchronized;
      checkReachesTarget(prof, c);
    }
  }
  INFO("synchronized " << synchronized << " of " << count);
  CHECK(synchronized >= count / 2);
}

// The search found the best split. The planner's time is the earliest at which both axes of one
// split arrive together (each within its share of the limits), minimised over the splits that keep
// |v| ≤ v_max. Against a brute force, for a start within v_max: over 200 evenly spaced α that keep
// the circle, no split lets both axes arrive together (the slower axis's own profile, the other
// stretched by planMotion1DTimed, tried every 5 ms from the slower axis's time on) 1 % sooner than
// the reported time; the reported time is no sooner than the slower axis of the best such split
// (a dense scan of 2000 α: a lower bound for every common time) nor than either axis alone with
// the full limits (a lower bound for any motion within |v| ≤ v_max, |a| ≤ a_max).
namespace {

// The earliest common arrival time of split α [s] among durations `step` apart from its slower
// axis's time up to `until`; ∞ where none fits.
double bruteCommonTime(const Case2D& c, double alpha, double until, double step) {
  const Profile2D split = splitProfile(c, alpha);
  if (!std::isfinite(split.time)) return std::numeric_limits<double>::infinity();
  const double cx = std::max(0.0, std::cos(alpha)), sy = std::max(0.0, std::sin(alpha));
  const MotionLimits1D lx{c.robot.v_max * cx, c.robot.a_max * cx}, ly{c.robot.v_max * sy, c.robot.a_max * sy};
  for (double D = split.time; D <= until; D += step) {
    const bool x_fits =
        split.x.time == D || std::isfinite(planMotion1DTimed(c.p0.x(), c.v0.x(), c.pt.x(), c.vt.x(), lx, D).time);
    const bool y_fits =
        split.y.time == D || std::isfinite(planMotion1DTimed(c.p0.y(), c.v0.y(), c.pt.y(), c.vt.y(), ly, D).time);
    if (x_fits && y_fits) return D;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

TEST_CASE("2D split angle is the best one against a brute force", "[model][motion2d][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  std::uint64_t checked = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const Case2D c = randomCase(rng, i);
    CAPTURE(i);
    SSL_CAPTURE_CASE(c);
    const Profile2D prof = plan(c);
    const double T = prof.time;
    CAPTURE(T, prof.alpha, prof.synchronized);
    REQUIRE(std::isfinite(T));
    REQUIRE(predictRobotArrivalTime(c.p0, c.v0, c.pt, c.vt, c.robot) == T);
    // The split at the reported α is no slower than the reported time (equal unless an early
    // axis had to be stretched to a later common time).
    const double at_alpha = splitProfile(c, prof.alpha).time;
    CAPTURE(at_alpha);
    REQUIRE(at_alpha <= T + 1e-9);

    if (c.v0.norm() > c.robot.v_max) continue;  // over-speed start: see the section comment
    const SplitScan scan = scanSplits(c, 2000);
    CAPTURE(scan.best_within_limits, scan.alpha_within_limits, scan.best_any, scan.alpha_any);
    if (scan.anyWithinLimits()) {
      REQUIRE(T >= 0.99 * scan.best_within_limits);
      double best_common = std::numeric_limits<double>::infinity(), best_alpha = 0;
      for (int k = 0; k < 200; ++k) {
        const double alpha = 0.5 * kPi * k / 199;
        if (maxSpeedFrom(splitProfile(c, alpha), 0.0) > c.robot.v_max + 1e-9) continue;
        const double common = bruteCommonTime(c, alpha, 0.99 * T, 0.005);
        if (common < best_common) {
          best_common = common;
          best_alpha = alpha;
        }
      }
      CAPTURE(best_common, best_alpha);
      REQUIRE(best_common >= 0.99 * T);
      ++checked;
    }
    const double full_x = fullLimitsTime(c.p0.x(), c.v0.x(), c.pt.x(), c.vt.x(), c.robot);
    const double full_y = fullLimitsTime(c.p0.y(), c.v0.y(), c.pt.y(), c.vt.y(), c.robot);
    CAPTURE(full_x, full_y);
    REQUIRE(T >= std::max(full_x, full_y) - 1e-9);
  }
  CHECK(checked >= count / 3);
}

}  // namespace ssl
