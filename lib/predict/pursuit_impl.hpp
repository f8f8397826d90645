// The definitions of pursuit.hpp's SSL_HD functions: the one source of the pursuit and interception
// prediction (Algorithm 1 and the fast search) for the host and the CUDA device. Included by
// predict/pursuit.hpp; include that header, not this one.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/model/robot_motion_2d.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl {
namespace detail::pursuit {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// The fast method's bracketing steps: never longer than this [s], so that a crossing of T(t) = t
// that lasts a short while (a ball passing close in front of the robot) is not stepped over.
inline constexpr double kFastMaxStep_s = 0.2;
// The ball's speed must be strictly within the robot's v_max for a matched arrival [m/s].
inline constexpr double kSpeedMargin_mps = 1e-9;

// The ball's straight path, cut where it stops or leaves the playing area.
struct BallPath {
  BallParams params;
  BallPhases phases;
  Vec2 p0 = Vec2::Zero();
  Vec2 dir = Vec2::Zero();
  double t_end = 0;  ///< end of the search: the stop, or the exit from the field [s]
  bool leaves_field = false;

  SSL_HD Vec2 positionAt(double t) const { return p0 + dir * ballDistanceAt(phases, params, t); }
  SSL_HD Vec2 velocityAt(double t) const { return dir * ballSpeedAt(phases, params, t); }
};

// Distance along the ray p + s·dir to the edge of the playing area (∞ when dir is zero).
SSL_HD inline double distanceToFieldEdge(const FieldGeometry& field, const Vec2& p, const Vec2& dir) {
  double s = kInf;
  const double half[2] = {0.5 * field.length, 0.5 * field.width};
  for (int axis = 0; axis < 2; ++axis) {
    if (dir[axis] > 0) s = std::min(s, (half[axis] - p[axis]) / dir[axis]);
    if (dir[axis] < 0) s = std::min(s, (-half[axis] - p[axis]) / dir[axis]);
  }
  return std::max(0.0, s);
}

SSL_HD inline BallPath makeBallPath(const PredictParams& params, const PursuitScenario& sc) {
  BallPath path;
  path.params = params.ball;
  path.phases = ballPhases(params.ball, sc.ball_vel.norm());
  path.p0 = sc.ball_pos;
  path.dir = unitOrZero(sc.ball_vel);
  path.t_end = path.phases.stop_time;
  if (!isInsideField(params.field, sc.ball_pos)) {
    path.leaves_field = true;  // already outside the field lines (on the boundary)
    path.t_end = 0;
    return path;
  }
  const double s_out = distanceToFieldEdge(params.field, sc.ball_pos, path.dir);
  if (s_out < path.phases.stop_distance) {
    path.leaves_field = true;
    path.t_end = ballTimeToTravel(path.phases, params.ball, s_out);
  }
  return path;
}

// The first time the ball is slow enough for a robot to arrive matching its speed [s].
SSL_HD inline double timeBallSlowerThan(const BallPath& path, double speed) {
  const BallPhases& ph = path.phases;
  if (ph.speed0 <= speed) return 0.0;
  if (ph.switch_speed <= speed) return (ph.speed0 - speed) / -path.params.acc_slide;
  return ph.switch_time + (ph.switch_speed - speed) / -path.params.acc_roll;
}

// The ball's state at one time t of the search, and the robot's time to it once evaluated: what
// resultAt reports when t is accepted, so that nothing is computed twice.
struct Sample {
  double t = 0;                   ///< [s]
  double speed = 0;               ///< the ball's speed [m/s]
  Vec2 point = Vec2::Zero();      ///< P(t) [m]
  Vec2 ball_vel = Vec2::Zero();   ///< v(t) [m/s]
  bool matchable = false;         ///< |v(t)| within v_max (by kSpeedMargin_mps): the robot can match it
  bool evaluated = false;         ///< motion_time holds the full evaluation
  double motion_time = kInf;      ///< the robot's time to P(t), arriving with the target velocity of
                                  ///< the method (pursuit: v(t), ∞ when not matchable; else at rest) [s]
};

// The full evaluations of one search: how many, and the latest few (t, T(t) − t); and how the
// fast search went: whether it bracketed around an estimate (a hint's or a Newton step's), and the
// gap's slope at its accepted crossing (see noteCrossing).
struct EvaluationLog {
  static constexpr int kSize = 8;
  int count = 0;
  double t[kSize] = {};      ///< [s]
  double value[kSize] = {};  ///< T(t) − t [s]
  bool estimated = false;    ///< a bracket was placed around an estimate of the crossing
  double crossing_slope = std::numeric_limits<double>::quiet_NaN();  ///< d(T − t)/dt there [s/s]:
                                                                      ///< NaN where no evaluation is
                                                                      ///< kSlopeBase_s away
  double near_slope = std::numeric_limits<double>::quiet_NaN();  ///< the bracket's slope estimate
                                                                  ///< where it accepted (NaN: none)

  SSL_HD void add(double t_s, double value_s) {
    t[count % kSize] = t_s;
    value[count % kSize] = value_s;
    ++count;
  }
};

// T(t) − t for one of the two methods, counting evaluations.
struct Gap {
  const PredictParams* params;
  const PursuitScenario* sc;
  const BallPath* path;
  bool pursuit;
  double detour;
  EvaluationLog* log;

  SSL_HD Sample ballAt(double t) const {
    Sample s;
    s.t = t;
    s.point = path->positionAt(t);
    s.speed = ballSpeedAt(path->phases, path->params, t);
    s.ball_vel = path->dir * s.speed;  // path->velocityAt(t)
    s.matchable = s.ball_vel.norm() <= params->robot.v_max - kSpeedMargin_mps;
    return s;
  }
  // The velocity the method arrives with at s (pursuit: the ball's; interception: at rest).
  SSL_HD Vec2 targetVelocity(const Sample& s) const { return pursuit ? s.ball_vel : Vec2::Zero(); }

  // The full evaluation of T at s (counted): its motion time.
  SSL_HD void evaluate(Sample& s) const {
    s.evaluated = true;
    s.motion_time = pursuit && !s.matchable ? kInf
                                            : predictRobotArrivalTime(sc->robot_pos, sc->robot_vel, s.point,
                                                                      targetVelocity(s), params->robot);
    log->add(s.t, value(s));
  }
  // T(t) − t of an evaluated sample.
  SSL_HD double value(const Sample& s) const { return (s.motion_time + detour) - s.t; }

  // A lower bound on T(t) − t at s, cheap (no search over the split), where the robot starts within
  // v_max; else the exact value (s evaluated then).
  SSL_HD double lowerBound(Sample& s) const {
    if (sc->robot_vel.norm() > params->robot.v_max) {
      evaluate(s);
      return value(s);
    }
    if (pursuit && !s.matchable) return kInf;
    return robotArrivalTimeLowerBound(sc->robot_pos, sc->robot_vel, s.point, targetVelocity(s), params->robot) +
           detour - s.t;
  }
};

// The result at an accepted sample: its own evaluation where it has one with the arrival velocity
// reported (bit for bit what evaluating again would give), else the robot's time computed here.
SSL_HD inline PursuitResult resultAt(const Gap& gap, const Sample& s, SearchMethod method) {
  PursuitResult r;
  r.method = method;
  r.mode = gap.pursuit ? PredictMode::kPursuit : PredictMode::kIntercept;
  r.point = s.point;
  r.ball_velocity = s.ball_vel;
  r.robot_velocity = gap.pursuit && s.matchable ? s.ball_vel : Vec2::Zero();
  r.detour_cost = gap.detour;
  r.robot_motion_time = s.evaluated && (s.matchable || !gap.pursuit)
                            ? s.motion_time
                            : predictRobotArrivalTime(gap.sc->robot_pos, gap.sc->robot_vel, r.point,
                                                      r.robot_velocity, gap.params->robot);
  // The robot has the ball when both are there: T_k (the paper's T_best) when the robot is the
  // later one, the ball's time t when the robot waits for it.
  r.time = std::max(r.robot_motion_time + gap.detour, s.t);
  return r;
}

// Special cases: the ball stops, or leaves the field, first. The point is the stop point (reached
// at rest) or the last point inside (reached as the method would: with the ball's velocity for
// pursuit when the robot can match it, else at rest). `last` is the sample at the path's end.
SSL_HD inline PursuitResult resultUncaught(const Gap& gap, const Sample& last, SearchMethod method) {
  PursuitResult r = resultAt(gap, last, method);
  if (!std::isfinite(r.time)) {
    r.robot_velocity = Vec2::Zero();
    r.robot_motion_time = predictRobotArrivalTime(gap.sc->robot_pos, gap.sc->robot_vel, r.point, Vec2::Zero(),
                                                  gap.params->robot);
    r.time = std::max(r.robot_motion_time + gap.detour, last.t);
  }
  r.out_of_field = gap.path->leaves_field;
  r.ball_stopped = !gap.path->leaves_field;
  return r;
}

// Case: scan, the paper's Algorithm 1. t_k = kΔt; accept the first k with T_k − t_k ≤ threshold.
// For pursuit the threshold is t_thres: the paper's |T_k − t_k| ≤ t_thres gives the same k, since
// T − t starts ≥ 0, unless one step jumps over the whole band, where the paper's loop would run
// past the crossing to the stop. For interception it is 0 (at rest no later than the ball).
SSL_HD inline PursuitResult searchScan(const Gap& gap, double threshold, double dt) {
  const BallPath& path = *gap.path;
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (t > path.t_end) {
      // P_k has left the field (or the ball has stopped): the last point inside is where the path
      // crosses the field line, between P_(k-1) and P_k; or the stop point.
      return resultUncaught(gap, gap.ballAt(path.t_end), SearchMethod::kScan);
    }
    Sample s = gap.ballAt(t);
    gap.evaluate(s);
    if (gap.value(s) <= threshold) {
      return resultAt(gap, s, SearchMethod::kScan);
    }
  }
}

// The fast search's view of the gap: open(s) > 0 while s is not yet accepted.
struct FastGap {
  const Gap* gap;
  double threshold;
  double h_min;  ///< the scan's grid step Δt [s]
  double t_start;  ///< the search's first point [s]
  bool newton = true;  ///< pursuit may bracket around a Newton estimate (searchFastFrom)

  SSL_HD double open(Sample& s) const {
    gap->evaluate(s);
    return gap->value(s) - threshold;
  }
  // While the cheap lower bound already keeps the gap open, it stands in for the gap: the steps
  // it gives are no longer than the true gap would give.
  SSL_HD double openBound(Sample& s) const {
    const double bound = gap->lowerBound(s) - threshold;
    return bound > 0 || s.evaluated ? bound : open(s);
  }
};

// The slope of the gap at an accepted crossing, for the next problem's warm start: the secant to
// the nearest full evaluation at least kSlopeBase_s away (closer ones are dominated by the 2D
// model's own tolerance); NaN when there is none.
inline constexpr double kSlopeBase_s = 1e-3;

// Where the gap falls faster than this at the crossing, the reported time T (= t + t_thres there)
// falls faster than t (dT/dt = slope + 1 < −1 with a margin for the secant's error): any two
// brackets of width kFastTimeTolerance_s may report times further apart than that tolerance. There
// the search makes the same brackets as the search without estimates (search, below), so that
// where the answer depends on the bracket, it is one answer; and a Newton bracket (searchFastFrom)
// is not tried where the closing rate measured is that steep [s/s].
inline constexpr double kSteepGapSlope = -1.5;

SSL_HD inline void recordCrossing(PursuitHint* hint, const Gap& gap, const Sample& accepted) {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double nearest = kInf;
  const EvaluationLog& log = *gap.log;
  const int kept = log.count < EvaluationLog::kSize ? log.count : EvaluationLog::kSize;
  for (int k = 0; k < kept; ++k) {
    const double dt = accepted.t - log.t[k];
    if (std::abs(dt) >= kSlopeBase_s && std::abs(dt) < nearest && std::isfinite(log.value[k])) {
      nearest = std::abs(dt);
      slope = (gap.value(accepted) - log.value[k]) / dt;
    }
  }
  gap.log->crossing_slope = slope;
  if (hint != nullptr) hint->push(accepted.t, slope);
}

// Case: fast, from an open sample `lo` on (every grid point before it is open then: see below).
// Step forward while the gap is open, with steps that cannot jump over the acceptance, then refine
// the bracket by regula falsi (Illinois) to kFastTimeTolerance_s and report its accepted end.
// How far may a step go? The steps land on points of the scan's own grid (t = kΔt: the last one
// within the step, at least the next one), so the method evaluates only points the scan evaluates.
// - Pursuit: the gap does not reopen once closed. A robot that reaches the ball's state at some
//   time can shadow the ball from then on (the ball is slower than v_max and decelerates at less
//   than a_max: 3.0 < 3.5 m/s² by default), so T(t + h) ≤ T(t) + h and T(t) − t never grows
//   (for the exact time-optimal T; the split model's T comes close enough that no disagreement
//   shows in 600,000 random predictions). A step cannot jump over the
//   acceptance then; it is only kept short for a narrow bracket: the gap over its closing rate,
//   1 + 2·s/v_max (s the ball's speed at the step's start; it slows) or what the last step
//   measured, at most kFastMaxStep_s. Once two full evaluations in a row are open, the closing
//   rate they measured gives a Newton estimate of the crossing, and the crossing is bracketed there
//   (NearSearch, as searchFastWarm does from a hint): safe for the same reason, and when the
//   brackets miss, the steps go on from the latest open point.
// - Interception: a robot waiting at rest cannot shadow the ball, and T(t) − t ≤ 0 can last a
//   short while (the ball passing close by). Moving a target at rest by δ changes the time-optimal
//   arrival by at most 2·sqrt(δ/a_max) (a rest-to-rest move of δ), and the ball moves at most s·h
//   in a step h, so a step with h + 2·sqrt(s·h/a_max) < gap cannot jump over a crossing:
//   sqrt(h) = sqrt(b² + gap) − b, b = sqrt(s/a_max). Close to a crossing that is shorter than Δt
//   and the method walks the grid point by point: a window shorter than Δt is found by both
//   methods or by neither.
SSL_HD inline bool searchNear(const FastGap& f, const Sample& lo, double g_lo, double closing_rate, PursuitHint* hint,
                              PursuitResult& out, Sample& latest_open, double& g_latest);

SSL_HD inline PursuitResult searchFastFrom(const FastGap& f, Sample lo, double g_lo, PursuitHint* hint,
                                           bool estimated = false) {
  const Gap& gap = *f.gap;
  const BallPath& path = *gap.path;
  const double h_min = f.h_min;
  double closing_rate = 0;  // how fast the gap closed over the last step [s/s]
  const double max_step = kFastMaxStep_s;  // a copy: std::min takes references, which device
                                           // code cannot bind to a namespace-scope constant
  for (;;) {
    if (lo.t >= path.t_end) {
      if (hint != nullptr) hint->push(kInf, kInf);  // no crossing: the path's end for a neighbour
      return resultUncaught(gap, lo, SearchMethod::kFast);
    }
    const double ball_speed = lo.speed;
    const double rate = std::max(1.0 + 2.0 * ball_speed / gap.params->robot.v_max, closing_rate);
    double step = std::isfinite(g_lo) ? std::min(g_lo / rate, max_step) : max_step;
    if (!gap.pursuit && std::isfinite(g_lo)) {
      const double b = std::sqrt(ball_speed / gap.params->robot.a_max);
      const double root = std::sqrt(b * b + g_lo) - b;
      step = std::min(step, root * root);
    }
    // On the scan's grid: the last grid point within the step, or the next one.
    const double next = std::floor(lo.t / h_min + 1e-9) + 1.0;
    double t_hi = std::max(next, std::floor((lo.t + step) / h_min + 1e-9)) * h_min;
    Sample hi = gap.ballAt(std::min(t_hi, path.t_end));
    const double g_hi = f.openBound(hi);
    closing_rate = std::isfinite(g_lo) && std::isfinite(g_hi) ? (g_lo - g_hi) / (hi.t - lo.t) : 0.0;
    if (g_hi > 0 && gap.pursuit && f.newton && !estimated && lo.evaluated && hi.evaluated && closing_rate > 0 &&
        closing_rate < -kSteepGapSlope) {
      // Pursuit, two full evaluations still open: a Newton step with the closing rate they measured
      // estimates the crossing; bracket it there (at most kWarmAttempts tries), else step on from
      // the latest open point.
      estimated = true;
      gap.log->estimated = true;
      PursuitResult out;
      Sample latest = hi;
      double g_latest = g_hi;
      if (searchNear(f, hi, g_hi, closing_rate, hint, out, latest, g_latest)) return out;
      lo = latest;
      g_lo = g_latest;
      closing_rate = 0;
      continue;
    }
    if (g_hi <= 0) {
      // Bracket [lo, hi] with g_lo > 0 ≥ g_hi: refine; `hi` stays the accepted end.
      double a = lo.t, fa = g_lo, fb = g_hi;
      int side = 0;
      while (hi.t - a > kFastTimeTolerance_s) {
        const double b = hi.t;
        double c = std::isfinite(fa) ? (a * fb - b * fa) / (fb - fa) : 0.5 * (a + b);
        // Keep c inside and away from the ends by a fraction of the bracket.
        const double guard = 0.05 * (b - a);
        c = std::clamp(c, a + guard, b - guard);
        Sample mid = gap.ballAt(c);
        const double fc = f.open(mid);
        if (fc <= 0) {
          hi = mid;
          fb = fc;
          if (side == -1 && std::isfinite(fa)) fa *= 0.5;
          side = -1;
        } else {
          a = c;
          fa = fc;
          if (side == 1) fb *= 0.5;
          side = 1;
        }
      }
      recordCrossing(hint, gap, hi);
      return resultAt(gap, hi, SearchMethod::kFast);
    }
    lo = hi;
    g_lo = g_hi;
  }
}

// Case: fast, cold: from the search's first point.
SSL_HD inline PursuitResult searchFastCold(const FastGap& f, PursuitHint* hint) {
  const Gap& gap = *f.gap;
  Sample lo = gap.ballAt(f.t_start);
  const double g_lo = f.openBound(lo);
  if (g_lo <= 0) {
    if (hint != nullptr) hint->clear();  // accepted at the start: no crossing for a neighbour
    return resultAt(gap, lo, SearchMethod::kFast);
  }
  return searchFastFrom(f, lo, g_lo, hint);
}

// Case: fast, warm-started (pursuit only): the crossing is first looked for in a bracket of width
// kWarmBracket_s around the estimate the hint gives (a neighbouring problem's crossings), placed
// within one interval (t_(k-1), t_k] of the scan's grid (its ends the search's start and the path's
// end where they fall inside). Why that is safe: pursuit's gap does not reopen once closed (see
// searchFastFrom), so an open point a means every grid point up to a is open, and a closed point b
// means t_k is closed: with t_(k-1) ≤ a < b ≤ t_k, t_k is the scan's first accepted point, as the
// cold search would find it, and b − a ≤ kFastTimeTolerance_s is the cold search's final bracket.
// An open point at the path's end means the ball is never caught. A missed bracket gives a new
// estimate (a Newton step with the hint's slope from the point just evaluated); after
// kWarmAttempts the cold search takes over from the latest open point (or from the start when none
// is known), so a wrong hint costs evaluations, never the answer. Interception has no such
// monotonicity (its gap may close for a short while and reopen): it stays cold.
inline constexpr double kWarmBracket_s = 0.9 * kFastTimeTolerance_s;  // within the tolerance, rounding included
inline constexpr int kWarmAttempts = 3;

// The bracket attempts around an estimate of the crossing (pursuit only; see searchFastWarm): what
// is known so far, and one attempt at a time.
struct NearSearch {
  const FastGap* f = nullptr;
  double slope = -1.0;  ///< the gap's slope estimate near the crossing [s/s], < 0
  bool slope_known = false;  ///< slope was measured (a hint's, a closing rate, a secant), not guessed
  Sample lo, hi;  ///< the latest open and the earliest closed sample known
  double g_lo = 0, g_hi = 0;
  bool have_lo = false, have_hi = false;

  // A full evaluation seen: the secant to the other side's known exact value updates the slope.
  SSL_HD void secant(const Sample& s, double g, const Sample& other, double g_other, bool have_other) {
    if (!have_other || !other.evaluated || !(std::abs(s.t - other.t) >= kSlopeBase_s)) return;
    const double m = (g - g_other) / (s.t - other.t);
    if (m < 0 && std::isfinite(m)) {
      slope = m;
      slope_known = true;
    }
  }

  // One bracket of width kWarmBracket_s around t_e; true with `out` set when it decides the search.
  // Updates t_e (a Newton step from the point it evaluated) when it does not.
  SSL_HD bool attempt(double& t_e, PursuitHint* hint, PursuitResult& out) {
    const Gap& gap = *f->gap;
    const BallPath& path = *gap.path;
    const double w = kWarmBracket_s;
    if (have_lo) t_e = std::max(t_e, lo.t + 0.5 * w);
    if (have_hi) t_e = std::min(t_e, hi.t - 0.5 * w);
    t_e = std::min(t_e, path.t_end);
    if (!(t_e > f->t_start + w)) {  // at the start: the cold search's first evaluation
      t_e = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
    // The grid interval (t_(k-1), t_k] holding t_e, cut to what is not known yet.
    const double k = std::ceil(t_e / f->h_min - 1e-9);
    double left = std::max((k - 1.0) * f->h_min, f->t_start);
    double right = std::min(k * f->h_min, path.t_end);
    if (have_lo && lo.t >= left) left = lo.t;
    if (have_hi && hi.t <= right) right = hi.t;
    const double b_t = std::min(std::max(t_e - 0.5 * w, left) + w, right);
    const double a_t = std::max(b_t - w, left);
    if (!(a_t < b_t)) {
      t_e = std::numeric_limits<double>::quiet_NaN();
      return false;
    }
    const bool a_known = have_lo && a_t == lo.t;
    Sample a = a_known ? lo : gap.ballAt(a_t);
    const double g_a = a_known ? g_lo : f->openBound(a);
    if (g_a <= 0) {  // closed at a (evaluated): the crossing is before it
      secant(a, g_a, lo, g_lo, have_lo);
      hi = a;
      g_hi = g_a;
      have_hi = true;
      t_e = a.t - g_a / slope;
      return false;
    }
    lo = a;
    g_lo = g_a;
    have_lo = true;
    const bool b_known = have_hi && b_t == hi.t;
    Sample b = b_known ? hi : gap.ballAt(b_t);
    const double g_b = b_known ? g_hi : f->open(b);
    if (g_b <= 0) {
      recordCrossing(hint, gap, b);
      if (slope_known) gap.log->near_slope = slope;
      out = resultAt(gap, b, SearchMethod::kFast);
      return true;
    }
    if (b.t >= path.t_end) {  // open at the path's end: never caught
      if (hint != nullptr) hint->push(kInf, kInf);
      out = resultUncaught(gap, b, SearchMethod::kFast);
      return true;
    }
    secant(b, g_b, hi, g_hi, have_hi);
    lo = b;
    g_lo = g_b;
    t_e = b.t - g_b / slope;
    return false;
  }
};

SSL_HD inline bool searchNear(const FastGap& f, const Sample& lo, double g_lo, double closing_rate, PursuitHint* hint,
                              PursuitResult& out, Sample& latest_open, double& g_latest) {
  NearSearch near;
  near.f = &f;
  near.slope = -closing_rate;
  near.slope_known = true;
  near.lo = lo;
  near.g_lo = g_lo;
  near.have_lo = true;
  double t_e = lo.t + g_lo / closing_rate;
  for (int attempt = 0; attempt < kWarmAttempts && std::isfinite(t_e); ++attempt) {
    if (near.attempt(t_e, hint, out)) return true;
  }
  latest_open = near.lo;
  g_latest = near.g_lo;
  return false;
}

SSL_HD inline PursuitResult searchFastWarm(const FastGap& f, PursuitHint& hint) {
  const Gap& gap = *f.gap;
  const BallPath& path = *gap.path;
  NearSearch near;
  near.f = &f;
  if (std::isfinite(hint.slope) && hint.slope < 0) {
    near.slope = hint.slope;
    near.slope_known = true;
  }
  double t_e = hint.estimate();
  if (t_e >= path.t_end && path.t_end > f.t_start) {
    // The neighbour's ball got away (or the estimate is past the end): open at the path's end means
    // open all along, and the lower bound may tell.
    Sample end = gap.ballAt(path.t_end);
    const double g_end = f.openBound(end);
    if (g_end > 0) {
      hint.push(kInf, kInf);
      return resultUncaught(gap, end, SearchMethod::kFast);
    }
    near.hi = end;
    near.g_hi = g_end;
    near.have_hi = true;
    t_e = end.t - g_end / near.slope;
  }
  PursuitResult out;
  if (std::isfinite(t_e)) gap.log->estimated = true;
  for (int attempt = 0; attempt < kWarmAttempts && std::isfinite(t_e); ++attempt) {
    if (near.attempt(t_e, &hint, out)) return out;
  }
  if (near.have_lo) return searchFastFrom(f, near.lo, near.g_lo, &hint, /*estimated=*/true);
  return searchFastCold(f, &hint);
}

SSL_HD inline PursuitResult search(const PredictParams& params, const PursuitScenario& sc, SearchMethod method,
                                   bool pursuit, PursuitHint* hint) {
  const BallPath path = makeBallPath(params, sc);
  EvaluationLog log;
  const double detour = pursuit ? detourCost(params.pursuit, sc.robot_pos, sc.ball_pos, sc.ball_vel) : 0.0;
  const Gap gap{&params, &sc, &path, pursuit, detour, &log};
  // Pursuit accepts |T − t| ≤ t_thres (Algorithm 1); interception, the robot at rest no later than
  // the ball (T ≤ t).
  const double threshold = pursuit ? params.pursuit.t_thres : 0.0;
  PursuitResult r;
  if (method == SearchMethod::kScan) {
    r = searchScan(gap, threshold, params.pursuit.dt);
  } else {
    const double t_begin = pursuit ? timeBallSlowerThan(path, params.robot.v_max - 2 * kSpeedMargin_mps) : 0.0;
    const FastGap f{&gap, threshold, params.pursuit.dt, std::min(t_begin, path.t_end)};
    const PursuitHint before = hint != nullptr ? *hint : PursuitHint{};
    FastGap plain = f;
    plain.newton = false;
    if (pursuit && hint != nullptr && hint->slope < kSteepGapSlope) {
      r = searchFastCold(plain, hint);  // the neighbour's crossing was steep: this one likely is too
    } else {
      r = pursuit && hint != nullptr ? searchFastWarm(f, *hint) : searchFastCold(f, nullptr);
    }
    const double slope = std::isfinite(log.crossing_slope) ? log.crossing_slope : log.near_slope;
    if (log.estimated && !(slope >= kSteepGapSlope)) {
      // Steep, or not known not to be: the reported time may move faster than the crossing, and a
      // bracket placed elsewhere could move it by more than the tolerance. Search again the way
      // without estimates does.
      if (hint != nullptr) *hint = before;
      r = searchFastCold(plain, hint);
    }
  }
  r.iterations = log.count;
  return r;
}

}  // namespace detail::pursuit

SSL_HD inline double PursuitHint::estimate() const {
  // Quadratic, linear or constant extrapolation from the crossings at hand (∞: none, the ball got away).
  if (!std::isfinite(t[0]) || !std::isfinite(t[1])) return t[0];
  if (!std::isfinite(t[2])) return 2.0 * t[0] - t[1];
  return 3.0 * t[0] - 3.0 * t[1] + t[2];
}

SSL_HD inline void PursuitHint::push(double crossing_s, double slope_sps) {
  t[2] = t[1];
  t[1] = t[0];
  t[0] = crossing_s;
  if (std::isfinite(slope_sps)) slope = slope_sps;
}

SSL_HD inline void PursuitHint::clear() { *this = PursuitHint{}; }

SSL_HD inline double detourCost(const PursuitParams& params, const Vec2& robot_pos, const Vec2& ball_pos,
                                const Vec2& ball_vel) {
  const Vec2 robot_to_ball = ball_pos - robot_pos;
  const double r = robot_to_ball.norm();
  const double speed = ball_vel.norm();
  if (r < 1e-12 || speed < 1e-12) return 0.0;
  const double cos_theta = std::clamp(ball_vel.dot(robot_to_ball) / (speed * r), -1.0, 1.0);
  return params.w1 * std::exp(-r / params.w2) * (1.0 - cos_theta);
}

SSL_HD inline PursuitResult predictPursuit(const PredictParams& params, const PursuitScenario& scenario,
                                           SearchMethod method, PursuitHint* hint) {
  return detail::pursuit::search(params, scenario, method, /*pursuit=*/true, hint);
}

SSL_HD inline PursuitResult predictInterception(const PredictParams& params, const PursuitScenario& scenario,
                                                SearchMethod method) {
  return detail::pursuit::search(params, scenario, method, /*pursuit=*/false, nullptr);
}

SSL_HD inline PursuitResult predict(const PredictParams& params, const PursuitScenario& scenario, PredictMode mode,
                                    SearchMethod method, PursuitHint* hint) {
  switch (mode) {
    case PredictMode::kPursuit: return predictPursuit(params, scenario, method, hint);
    case PredictMode::kIntercept: return predictInterception(params, scenario, method);
    case PredictMode::kBest: {
      PursuitResult pursuit = predictPursuit(params, scenario, method, hint);
      PursuitResult intercept = predictInterception(params, scenario, method);
      const int total = pursuit.iterations + intercept.iterations;
      PursuitResult& best = intercept.time < pursuit.time ? intercept : pursuit;
      best.iterations = total;
      return best;
    }
  }
  SSL_DEMAND(false);
  return {};
}

}  // namespace ssl
