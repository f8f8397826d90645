#include "ssltool/pass/direct_kick.hpp"

#include <cmath>
#include <limits>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/pass/pass_cells.hpp"

namespace ssl {

DirectKick checkDirectKick(const PassFrame& frame, double heading, double omega) {
  const PassContext& ctx = frame.context();
  SSL_DEMAND(ctx.carrier >= 0);
  const PassParams& pp = ctx.pass;
  const double r = ctx.field.robot_radius + ctx.field.ball_radius;
  const double theta = heading + omega * pp.kick_delay;
  const Vec2 front(std::cos(theta), std::sin(theta));
  DirectKick out;
  out.kick_from = ctx.our[ctx.carrier].pos + r * front;

  // Shot: the widest open interval from the kick point, at max_flat_speed plus the rotation's speed.
  {
    const double v = pp.max_flat_speed;
    const double dir = theta + std::atan2(omega * r, v);
    out.kick_direction = dir;
    const PassCellResult shot = shootValue(ctx, out.kick_from);
    const double open = shot.parts[shoot_part::kOpenAngle];
    if (open > 0) {
      const double off = std::remainder(dir - shot.parts[shoot_part::kDirection], 2.0 * kPi);
      out.shot = std::abs(off) < 0.5 * open;
    }
  }
  // Pass: each receiver's nearest point on the ray.
  double best = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < ctx.n_our; ++k) {
    if (k == ctx.carrier || ctx.our[k].goalie) continue;
    const PassRobot& rec = ctx.our[k];
    // The kick speed is passCell's rule for the receiver's distance; the direction follows from it.
    const double d_guess = (rec.pos - out.kick_from).norm();
    const double v_kick =
        std::min(detail::pass_cells::flatKickSpeedArriving(ctx.ball, d_guess, pp.max_receive_speed), pp.max_flat_speed);
    const double dir = theta + std::atan2(omega * r, v_kick);
    const Vec2 u(std::cos(dir), std::sin(dir));
    const double s = (rec.pos - out.kick_from).dot(u);
    if (s < pp.min_pass_distance) continue;
    const Vec2 p = out.kick_from + s * u;
    if (!isInsideField(ctx.field, p)) continue;
    const double speed = std::hypot(v_kick, omega * r);
    const BallPhases phases = ballPhases(ctx.ball, speed);
    const double t_ball = ballTimeToTravel(phases, ctx.ball, s);
    if (!std::isfinite(t_ball)) continue;
    const double t_recv = arrivalTimeUpperBound(rec.pos, rec.vel, p, ctx.ours);
    const double intercept = detail::pass_cells::flatInterceptionMargin(ctx, out.kick_from, u, s, phases);
    const double margin = std::min(intercept, t_ball - t_recv);
    if (margin >= pp.margin_threshold && margin > best) {
      best = margin;
      out.pass = true;
      out.receiver = rec.id;
      out.receive_point = p;
      out.margin = margin;
    }
  }
  return out;
}

}  // namespace ssl
