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

// T(t) − t for one of the two methods, counting evaluations.
struct Gap {
  const PredictParams* params;
  const PursuitScenario* sc;
  const BallPath* path;
  bool pursuit;
  double detour;
  int* evaluations;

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
    ++*evaluations;
    s.evaluated = true;
    s.motion_time = pursuit && !s.matchable ? kInf
                                            : predictRobotArrivalTime(sc->robot_pos, sc->robot_vel, s.point,
                                                                      targetVelocity(s), params->robot);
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

// Case: fast. The same acceptance rule as the scan, found without evaluating every grid point:
// step forward while the gap is open, with steps that cannot jump over the acceptance, then
// refine the bracket by regula falsi (Illinois) to kFastTimeTolerance_s and report its accepted
// end.
// How far may a step go? The steps land on points of the scan's own grid (t = kΔt: the last one
// within the step, at least the next one), so the method evaluates only points the scan evaluates.
// - Pursuit: the gap does not reopen once closed. A robot that reaches the ball's state at some
//   time can shadow the ball from then on (the ball is slower than v_max and decelerates at less
//   than a_max: 3.0 < 3.5 m/s² by default), so T(t + h) ≤ T(t) + h and T(t) − t never grows
//   (for the exact time-optimal T; the split model's T comes close enough that no disagreement
//   shows in 600,000 random predictions). A step cannot jump over the
//   acceptance then; it is only kept short for a narrow bracket: the gap over its closing rate,
//   1 + 2·s/v_max (s the ball's speed at the step's start; it slows) or what the last step
//   measured, at most kFastMaxStep_s.
// - Interception: a robot waiting at rest cannot shadow the ball, and T(t) − t ≤ 0 can last a
//   short while (the ball passing close by). Moving a target at rest by δ changes the time-optimal
//   arrival by at most 2·sqrt(δ/a_max) (a rest-to-rest move of δ), and the ball moves at most s·h
//   in a step h, so a step with h + 2·sqrt(s·h/a_max) < gap cannot jump over a crossing:
//   sqrt(h) = sqrt(b² + gap) − b, b = sqrt(s/a_max). Close to a crossing that is shorter than Δt
//   and the method walks the grid point by point: a window shorter than Δt is found by both
//   methods or by neither.
SSL_HD inline PursuitResult searchFast(const Gap& gap, double threshold, double t_begin, double h_min) {
  const BallPath& path = *gap.path;
  // > 0 while not yet accepted.
  auto open = [&](Sample& s) {
    gap.evaluate(s);
    return gap.value(s) - threshold;
  };
  // While the cheap lower bound already keeps the gap open, it stands in for the gap: the steps
  // it gives are no longer than the true gap would give.
  auto openBound = [&](Sample& s) {
    const double bound = gap.lowerBound(s) - threshold;
    return bound > 0 || s.evaluated ? bound : open(s);
  };
  Sample lo = gap.ballAt(std::min(t_begin, path.t_end));
  double g_lo = openBound(lo);
  if (g_lo <= 0) return resultAt(gap, lo, SearchMethod::kFast);
  double closing_rate = 0;  // how fast the gap closed over the last step [s/s]
  const double max_step = kFastMaxStep_s;  // a copy: std::min takes references, which device
                                           // code cannot bind to a namespace-scope constant
  for (;;) {
    if (lo.t >= path.t_end) return resultUncaught(gap, lo, SearchMethod::kFast);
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
    const double g_hi = openBound(hi);
    closing_rate = std::isfinite(g_lo) && std::isfinite(g_hi) ? (g_lo - g_hi) / (hi.t - lo.t) : 0.0;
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
        const double fc = open(mid);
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
      return resultAt(gap, hi, SearchMethod::kFast);
    }
    lo = hi;
    g_lo = g_hi;
  }
}

SSL_HD inline PursuitResult search(const PredictParams& params, const PursuitScenario& sc, SearchMethod method,
                                   bool pursuit) {
  const BallPath path = makeBallPath(params, sc);
  int evaluations = 0;
  const double detour = pursuit ? detourCost(params.pursuit, sc.robot_pos, sc.ball_pos, sc.ball_vel) : 0.0;
  const Gap gap{&params, &sc, &path, pursuit, detour, &evaluations};
  // Pursuit accepts |T − t| ≤ t_thres (Algorithm 1); interception, the robot at rest no later than
  // the ball (T ≤ t).
  const double threshold = pursuit ? params.pursuit.t_thres : 0.0;
  PursuitResult r;
  if (method == SearchMethod::kScan) {
    r = searchScan(gap, threshold, params.pursuit.dt);
  } else {
    const double t_begin = pursuit ? timeBallSlowerThan(path, params.robot.v_max - 2 * kSpeedMargin_mps) : 0.0;
    r = searchFast(gap, threshold, t_begin, params.pursuit.dt);
  }
  r.iterations = evaluations;
  return r;
}

}  // namespace detail::pursuit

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
                                           SearchMethod method) {
  return detail::pursuit::search(params, scenario, method, /*pursuit=*/true);
}

SSL_HD inline PursuitResult predictInterception(const PredictParams& params, const PursuitScenario& scenario,
                                                SearchMethod method) {
  return detail::pursuit::search(params, scenario, method, /*pursuit=*/false);
}

SSL_HD inline PursuitResult predict(const PredictParams& params, const PursuitScenario& scenario, PredictMode mode,
                                    SearchMethod method) {
  switch (mode) {
    case PredictMode::kPursuit: return predictPursuit(params, scenario, method);
    case PredictMode::kIntercept: return predictInterception(params, scenario, method);
    case PredictMode::kBest: {
      PursuitResult pursuit = predictPursuit(params, scenario, method);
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
