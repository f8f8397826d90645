// The cell functions of the pass, shot and dribble point fields (the paper's "CUDA Module"; the
// Falcon2023 kernel of ssl-facts.md §4): one score in [0, 1] per point, higher is better, 0 where
// the point is excluded or the action infeasible, with the parts it is made of.
//
//   pass     the point as a receive point: the better of a flat pass (kicked so that it arrives no
//            faster than pass.max_receive_speed, at most pass.max_flat_speed; the two-phase model,
//            model/ball_model.hpp) and a chip (launched at pass.chip_angle, the slowest speed whose
//            first touchdown is the point, at most pass.max_chip_speed; ballistic, model/chip_model.hpp's
//            gravity; opponents reach it only where it is lower than pass.robot_height, and the receiver
//            takes it at the touchdown). Its margin [s] is the smaller of the interception margin (the
//            least, along the path, of the opponents' earliest arrival minus the ball's time, from the
//            opponent time field, pass/pass_context.hpp) and the receive margin (the ball's time minus
//            our best receiver's, arrivalTimeUpperBound at rest, pass/robot_bounds.hpp). Feasible when
//            margin ≥ pass.margin_threshold. Score: the weighted mean of the margin part
//            clamp(margin / margin_full), the time part 1 − clamp(ball_time / time_full) and the
//            receiver's shot part (shoot's score at the point).
//   shoot    the widest open angle of the opponent goal from the point, against every opponent's
//            reach: an opponent at distance D is a disk of radius reach + the farthest it can move in
//            the ball's time to D (reachDistanceUpperBound; shot at pass.max_flat_speed). Score:
//            clamp(open_angle / shot_angle_full).
//   dribble  the point as where the carrier takes the ball (within pass.dribble_max_distance of it):
//            the carrier's time there (its dribbling limits, upper bound) against the opponents'
//            earliest (the field); feasible when the margin ≥ margin_threshold; score: the weighted mean
//            of the margin part and the shot part there.
// Excluded (score 0, parts NaN): outside the field lines, in a defense area grown by
// pass.defense_margin, closer to the ball than pass.min_pass_distance (pass) or pass.ball_clearance
// (shoot, dribble), closer to an opponent than pass.opponent_clearance.
//
// The path's samples every ≤ path_step, each checked with the field's value against the ball's
// latest time in its half steps, so the interception margin is a lower bound of the exact one under
// the bounds: a pass called feasible is feasible against every opponent's motion within its limits.
// Units: m, s, m/s, rad; field frame F. SSL_HD: the serial, OpenMP and CUDA backends run this one
// source (compute/pass_field.hpp). Not modelled: our robots blocking, the ball's bounces after a
// chip's first touchdown, the kicker's turn to the kick direction.
#pragma once

#include <cmath>
#include <limits>

#include "ssltool/core/host_device.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/model/chip_model.hpp"
#include "ssltool/pass/pass_context.hpp"
#include "ssltool/pass/robot_bounds.hpp"

namespace ssl {

enum class PassFunction { kPass, kShoot, kDribble };

/// The parts a cell keeps (the most of any function).
inline constexpr int kPassParts = 8;

struct PassCellResult {
  double score = 0;                ///< [0, 1], higher is better; 0: excluded or infeasible
  double parts[kPassParts] = {};   ///< the function's parts (passPartNames); NaN where excluded
};

/// Pass parts: the margin min(interception, receive) [s], the ball's time to the point [s], our best
/// receiver's time [s], the interception margin [s], the shot angle there [rad] (NaN where the pass is
/// infeasible: not evaluated), the kick speed [m/s], chip (1) or flat (0), the receiver's id.
namespace pass_part {
inline constexpr int kMargin = 0, kBallTime = 1, kReceiverTime = 2, kInterceptionMargin = 3, kShotAngle = 4,
                     kKickSpeed = 5, kChip = 6, kReceiver = 7;
}
/// Shoot parts: the widest open angle [rad], the goal's whole angle [rad], the open interval's middle
/// direction [rad], the distance to the goal's centre [m], the ball's time to the goal line [s].
namespace shoot_part {
inline constexpr int kOpenAngle = 0, kGoalAngle = 1, kDirection = 2, kGoalDistance = 3, kBallTime = 4;
}
/// Dribble parts: the margin [s], the carrier's time [s], the opponents' earliest time [s], the shot
/// angle there [rad], the distance from the ball [m].
namespace dribble_part {
inline constexpr int kMargin = 0, kCarrierTime = 1, kOpponentTime = 2, kShotAngle = 3, kDistance = 4;
}

/// How many of the parts `function` uses.
SSL_HD inline int partCount(PassFunction function) {
  return function == PassFunction::kPass ? 8 : 5;
}

namespace detail::pass_cells {

SSL_HD inline double clamp01(double v) { return v < 0 ? 0.0 : (v > 1 ? 1.0 : v); }

SSL_HD inline PassCellResult excluded(PassFunction function) {
  PassCellResult r;
  for (int k = 0; k < partCount(function); ++k) r.parts[k] = std::numeric_limits<double>::quiet_NaN();
  return r;
}

/// In a defense area grown by `margin`.
SSL_HD inline bool inGrownDefenseArea(const FieldGeometry& field, const Vec2& p_F, double margin) {
  return std::abs(p_F.x()) >= 0.5 * field.length - field.defense_depth - margin &&
         std::abs(p_F.y()) <= 0.5 * field.defense_width + margin;
}

SSL_HD inline bool isExcluded(const PassContext& ctx, const Vec2& p_F, double ball_clearance) {
  if (!isInsideField(ctx.field, p_F) || inGrownDefenseArea(ctx.field, p_F, ctx.pass.defense_margin)) return true;
  if ((p_F - ctx.ball_pos).squaredNorm() < ball_clearance * ball_clearance) return true;
  const double c2 = ctx.pass.opponent_clearance * ctx.pass.opponent_clearance;
  for (int k = 0; k < ctx.n_their; ++k) {
    if ((p_F - ctx.their[k].pos).squaredNorm() < c2) return true;
  }
  return false;
}

/// Case sliding at arrival: v0² = v_r² + 2|acc_slide|·d, valid while v_r ≥ k_switch·v0. Case rolling:
/// v0²·(k² + |acc_roll|/|acc_slide|·(1 − k²)) = v_r² + 2|acc_roll|·d. The flat kick speed [m/s] that
/// arrives at distance `d` with speed `v_r` (the two-phase model, model/ball_model.hpp).
SSL_HD inline double flatKickSpeedArriving(const BallParams& ball, double d, double v_r) {
  const double as = -ball.acc_slide, ar = -ball.acc_roll, k = ball.k_switch;
  const double v_slide = std::sqrt(v_r * v_r + 2.0 * as * d);
  if (v_r >= k * v_slide) return v_slide;
  return std::sqrt((v_r * v_r + 2.0 * ar * d) / (k * k + ar / as * (1.0 - k * k)));
}

/// The least, over the flat path from `from` along unit `u` to distance `d`, of the opponents'
/// earliest arrival minus the ball's latest time in each sample's half steps [s]; +∞ without opponents.
SSL_HD inline double flatInterceptionMargin(const PassContext& ctx, const Vec2& from, const Vec2& u, double d,
                                            const BallPhases& phases) {
  const int n = d > 0 ? static_cast<int>(std::ceil(d / ctx.pass.path_step)) : 0;
  double margin = std::numeric_limits<double>::infinity();
  if (ctx.n_their == 0 || n == 0) return margin;
  const double step = d / n;
  for (int k = 0; k < n; ++k) {
    const Vec2 p = from + ((k + 0.5) * step) * u;
    const double t_ball = ballTimeToTravel(phases, ctx.ball, (k + 1) * step);
    margin = std::min(margin, ctx.opponent_time.at(p) - t_ball);
  }
  return margin;
}

/// The chip of the interception margin: horizontal speed `v_xy`, vertical `v_z` at the kick, flying
/// until its first touchdown at `d`; only the samples where the ball is lower than robot_height
/// somewhere in their half steps count.
SSL_HD inline double chipInterceptionMargin(const PassContext& ctx, const Vec2& u, double d, double v_xy,
                                            double v_z) {
  const int n = d > 0 ? static_cast<int>(std::ceil(d / ctx.pass.path_step)) : 0;
  double margin = std::numeric_limits<double>::infinity();
  if (ctx.n_their == 0 || n == 0) return margin;
  // z(t) = v_z·t − g·t²/2 > robot_height for t1 < t < t2 (none when the apex is lower).
  const double h = ctx.pass.robot_height;
  const double disc = v_z * v_z - 2.0 * kGravity_mps2 * h;
  double t1 = std::numeric_limits<double>::infinity(), t2 = t1;
  if (disc > 0) {
    t1 = (v_z - std::sqrt(disc)) / kGravity_mps2;
    t2 = (v_z + std::sqrt(disc)) / kGravity_mps2;
  }
  const double step = d / n;
  for (int k = 0; k < n; ++k) {
    const double t_start = k * step / v_xy, t_end = (k + 1) * step / v_xy;
    if (!(t_start < t1 || t_end > t2)) continue;  // over the robots all the way
    const Vec2 p = ctx.ball_pos + ((k + 0.5) * step) * u;
    margin = std::min(margin, ctx.opponent_time.at(p) - t_end);
  }
  return margin;
}

}  // namespace detail::pass_cells

/// The shot from `p_F` (see the header comment); parts as shoot_part.
SSL_HD inline PassCellResult shootValue(const PassContext& ctx, const Vec2& p_F) {
  PassCellResult r;
  const double hl = 0.5 * ctx.field.length, hw = 0.5 * ctx.field.goal_width - ctx.field.ball_radius;
  const double gx = ctx.attack_sign * hl;
  const Vec2 centre(gx, 0.0);
  const Vec2 to_centre = centre - p_F;
  const double dist = to_centre.norm();
  r.parts[shoot_part::kGoalDistance] = dist;
  const double base = std::atan2(to_centre.y(), to_centre.x());
  // Angles relative to the direction to the goal's centre, in (−π, π]: atan2(e × v, e · v).
  const Vec2 e = to_centre / dist;
  auto rel = [&](const Vec2& v) { return std::atan2(e.x() * v.y() - e.y() * v.x(), e.dot(v)); };
  const Vec2 post1 = Vec2(gx, -hw) - p_F, post2 = Vec2(gx, hw) - p_F;
  const double a_post1 = rel(post1), a_post2 = rel(post2);
  const double lo = std::min(a_post1, a_post2), hi = std::max(a_post1, a_post2);
  // The cone's edges as unit vectors, e_lo at the smaller relative angle.
  const Vec2 e_lo = (a_post1 <= a_post2 ? post1 : post2).normalized();
  const Vec2 e_hi = (a_post1 <= a_post2 ? post2 : post1).normalized();
  r.parts[shoot_part::kGoalAngle] = hi - lo;
  const BallPhases phases = ballPhases(ctx.ball, ctx.pass.max_flat_speed);
  const double t_goal = ballTimeToTravel(phases, ctx.ball, std::abs(gx - p_F.x()));
  r.parts[shoot_part::kBallTime] = t_goal;
  if (!std::isfinite(t_goal) || !(hi > lo)) {
    r.parts[shoot_part::kDirection] = base;
    return r;
  }
  // Each opponent's shadow [s_lo, s_hi] within [lo, hi], sorted by start (insertion, ≤ 16).
  double s_lo[kMaxTeamRobots], s_hi[kMaxTeamRobots];
  int n = 0;
  const double reach = ctx.field.robot_radius + ctx.field.ball_radius;
  for (int k = 0; k < ctx.n_their; ++k) {
    const Vec2 q = ctx.their[k].pos - p_F;
    const double d = q.norm();
    if (ctx.attack_sign * q.x() <= -reach) continue;  // behind the shooter
    const double t = ballTimeToTravel(phases, ctx.ball, d);
    const double radius = reach + reachDistanceUpperBound(std::isfinite(t) ? t : t_goal,
                                                          ctx.their[k].vel.norm(), ctx.theirs);
    double a_lo = -4.0, a_hi = 4.0;  // the whole circle when the shooter is within its reach
    if (radius < d) {
      // A shadow misses the cone when q lies outside it and more than asin(radius/d) from both
      // edges: for an edge e, dot(e, q) ≤ 0 or |e × q| > radius. Skips the trigonometry.
      const double c_lo = e_lo.x() * q.y() - e_lo.y() * q.x(), c_hi = e_hi.x() * q.y() - e_hi.y() * q.x();
      const bool inside = c_lo >= 0 && c_hi <= 0;
      if (!inside && !(e_lo.dot(q) > 0 && std::abs(c_lo) <= radius) && !(e_hi.dot(q) > 0 && std::abs(c_hi) <= radius)) {
        continue;
      }
      const double c = rel(q), w = std::asin(radius / d);
      a_lo = c - w;
      a_hi = c + w;
    }
    if (a_hi <= lo || a_lo >= hi) continue;
    int m = n++;
    while (m > 0 && s_lo[m - 1] > a_lo) {
      s_lo[m] = s_lo[m - 1];
      s_hi[m] = s_hi[m - 1];
      --m;
    }
    s_lo[m] = a_lo;
    s_hi[m] = a_hi;
  }
  double best = 0, best_mid = 0.5 * (lo + hi), cursor = lo;
  for (int k = 0; k <= n; ++k) {
    const double gap_end = k < n ? std::min(s_lo[k], hi) : hi;
    if (gap_end - cursor > best) {
      best = gap_end - cursor;
      best_mid = 0.5 * (cursor + gap_end);
    }
    if (k < n) cursor = std::max(cursor, s_hi[k]);
  }
  r.parts[shoot_part::kOpenAngle] = best;
  r.parts[shoot_part::kDirection] = base + best_mid;
  r.score = detail::pass_cells::clamp01(best / ctx.pass.shot_angle_full);
  return r;
}

/// The shoot field's cell: shootValue where the point is not excluded.
SSL_HD inline PassCellResult shootCell(const PassContext& ctx, const Vec2& p_F) {
  if (detail::pass_cells::isExcluded(ctx, p_F, ctx.pass.ball_clearance)) {
    return detail::pass_cells::excluded(PassFunction::kShoot);
  }
  return shootValue(ctx, p_F);
}

/// The pass field's cell at receive point `p_F` (see the header comment); parts as pass_part.
SSL_HD inline PassCellResult passCell(const PassContext& ctx, const Vec2& p_F) {
  using namespace detail::pass_cells;
  if (isExcluded(ctx, p_F, ctx.pass.min_pass_distance)) return excluded(PassFunction::kPass);
  PassCellResult r = excluded(PassFunction::kPass);
  // Our best receiver (not the carrier, not the goalie).
  double t_recv = std::numeric_limits<double>::infinity();
  int receiver = -1;
  for (int k = 0; k < ctx.n_our; ++k) {
    if (k == ctx.carrier || ctx.our[k].goalie || ctx.our[k].brake_time >= t_recv) continue;
    // arrivalTimeUpperBound with the braking of the frame (pass_context.hpp).
    const double t = ctx.our[k].brake_time + restToRestTime((p_F - ctx.our[k].stop).norm(), ctx.ours);
    if (t < t_recv) {
      t_recv = t;
      receiver = k;
    }
  }
  if (receiver < 0) return r;
  const Vec2 delta = p_F - ctx.ball_pos;
  const double d = delta.norm();
  const Vec2 u = delta / d;
  const PassParams& pp = ctx.pass;
  const double w_sum = pp.weight_margin + pp.weight_shot + pp.weight_time;
  // One option (flat or chip): its times and the value of its margin and time parts.
  struct Option {
    bool exists = false;
    double ball_time = 0, intercept = 0, margin = 0, kick_speed = 0, value = 0;
  };
  auto option = [&](double ball_time, double intercept, double kick_speed) {
    Option o;
    o.exists = true;
    o.ball_time = ball_time;
    o.intercept = intercept;
    o.margin = std::min(intercept, ball_time - t_recv);
    o.kick_speed = kick_speed;
    o.value = pp.weight_margin * clamp01(o.margin / pp.margin_full) +
              pp.weight_time * (1.0 - clamp01(ball_time / pp.time_full));
    return o;
  };
  // Flat: the slowest kick that arrives no faster than max_receive_speed, within max_flat_speed.
  Option flat, chip;
  const double v_flat = std::min(flatKickSpeedArriving(ctx.ball, d, pp.max_receive_speed), pp.max_flat_speed);
  const BallPhases phases = ballPhases(ctx.ball, v_flat);
  const double t_flat = ballTimeToTravel(phases, ctx.ball, d);
  if (std::isfinite(t_flat)) flat = option(t_flat, flatInterceptionMargin(ctx, ctx.ball_pos, u, d, phases), v_flat);
  // Chip: d = v²·sin(2θ)/g at the first touchdown, after T = d / (v·cos θ).
  const double v_chip = std::sqrt(d * kGravity_mps2 / ctx.chip_sin2);
  if (v_chip <= pp.max_chip_speed) {
    const double v_z = v_chip * ctx.chip_sin, v_xy = v_chip * ctx.chip_cos;
    chip = option(d / v_xy, chipInterceptionMargin(ctx, u, d, v_xy, v_z), v_chip);
  }
  const bool flat_ok = flat.exists && flat.margin >= pp.margin_threshold;
  const bool chip_ok = chip.exists && chip.margin >= pp.margin_threshold;
  // The feasible option of the higher value; neither feasible: the one of the larger margin, score 0.
  bool take_chip = false;
  if (flat_ok && chip_ok) take_chip = chip.value > flat.value;
  else if (flat_ok || chip_ok) take_chip = chip_ok;
  else take_chip = chip.exists && (!flat.exists || chip.margin > flat.margin);
  const Option& taken = take_chip ? chip : flat;
  if (taken.exists) {
    r.parts[pass_part::kMargin] = taken.margin;
    r.parts[pass_part::kBallTime] = taken.ball_time;
    r.parts[pass_part::kInterceptionMargin] = taken.intercept;
    r.parts[pass_part::kKickSpeed] = taken.kick_speed;
    r.parts[pass_part::kChip] = take_chip ? 1.0 : 0.0;
  }
  const double best_value = (flat_ok || chip_ok) ? taken.value : -1.0;
  r.parts[pass_part::kReceiverTime] = t_recv;
  r.parts[pass_part::kReceiver] = ctx.our[receiver].id;
  if (best_value < 0) return r;  // infeasible: score 0, the shot not evaluated (its part NaN)
  const PassCellResult shot = shootValue(ctx, p_F);
  r.parts[pass_part::kShotAngle] = shot.parts[shoot_part::kOpenAngle];
  r.score = clamp01((best_value + pp.weight_shot * shot.score) / w_sum);
  return r;
}

/// The dribble field's cell at `p_F` (see the header comment); parts as dribble_part.
SSL_HD inline PassCellResult dribbleCell(const PassContext& ctx, const Vec2& p_F) {
  using namespace detail::pass_cells;
  if (isExcluded(ctx, p_F, ctx.pass.ball_clearance)) return excluded(PassFunction::kDribble);
  const double dist = (p_F - ctx.ball_pos).norm();
  if (dist > ctx.pass.dribble_max_distance || ctx.carrier < 0) return excluded(PassFunction::kDribble);
  PassCellResult r;
  const PassRobot& carrier = ctx.our[ctx.carrier];
  const RobotParams limits{ctx.pass.dribble_speed, ctx.pass.dribble_acc};
  // The carrier moves the ball with it: its centre translates by the ball's displacement.
  const double t_carrier = arrivalTimeUpperBound(carrier.pos, carrier.vel, carrier.pos + (p_F - ctx.ball_pos), limits);
  const double t_opp = ctx.opponent_time.at(p_F);
  const double margin = t_opp - t_carrier;
  const PassCellResult shot = shootValue(ctx, p_F);
  r.parts[dribble_part::kMargin] = margin;
  r.parts[dribble_part::kCarrierTime] = t_carrier;
  r.parts[dribble_part::kOpponentTime] = t_opp;
  r.parts[dribble_part::kShotAngle] = shot.parts[shoot_part::kOpenAngle];
  r.parts[dribble_part::kDistance] = dist;
  if (!(margin >= ctx.pass.margin_threshold)) return r;
  const PassParams& pp = ctx.pass;
  r.score = clamp01((pp.weight_margin * clamp01(margin / pp.margin_full) + pp.weight_shot * shot.score) /
                    (pp.weight_margin + pp.weight_shot));
  return r;
}

/// The cell of `function` at `p_F`.
SSL_HD inline PassCellResult passFieldCell(PassFunction function, const PassContext& ctx, const Vec2& p_F) {
  switch (function) {
    case PassFunction::kPass: return passCell(ctx, p_F);
    case PassFunction::kShoot: return shootCell(ctx, p_F);
    case PassFunction::kDribble: return dribbleCell(ctx, p_F);
  }
  return PassCellResult{};
}

}  // namespace ssl
