#include "ssltool/pass/pass_context.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"
#include "ssltool/pass/robot_bounds.hpp"

namespace ssl {

PassContext makePassContext(const PassSetup& setup, const WorldState& state, std::optional<int> carrier_id,
                            std::string_view label) {
  SSL_DEMAND(state.ours.has_value());
  PassContext ctx;
  ctx.pass = setup.pass;
  ctx.ball = setup.ball;
  ctx.ours = setup.ours;
  ctx.theirs = setup.theirs;
  ctx.their_reaction_delay = setup.their_reaction_delay;
  ctx.field = setup.field;
  ctx.attack_sign = setup.attack_sign < 0 ? -1.0 : 1.0;
  ctx.chip_sin = std::sin(setup.pass.chip_angle);
  ctx.chip_cos = std::cos(setup.pass.chip_angle);
  ctx.chip_sin2 = std::sin(2.0 * setup.pass.chip_angle);
  for (const RobotState& robot : state.robots) {
    const bool ours = robot.team == *state.ours;
    PassRobot& slot = ours ? ctx.our[ctx.n_our++] : ctx.their[ctx.n_their++];
    slot.pos = robot.pos;
    slot.vel = robot.vel;
    slot.id = robot.id;
    slot.goalie = robot.goalie;
    if (ours) {  // arrivalTimeUpperBound's braking, once a frame
      slot.brake_time = robot.vel.norm() / setup.ours.a_max;
      slot.stop = robot.pos + (0.5 * slot.brake_time) * robot.vel;
    }
  }
  if (carrier_id) {
    for (int k = 0; k < ctx.n_our; ++k) {
      if (ctx.our[k].id == *carrier_id) ctx.carrier = k;
    }
    if (ctx.carrier < 0) {
      throw InputError(fmt::format("{}--carrier {}: no robot of ours has that id in the state", label, *carrier_id));
    }
  }
  if (state.ball) {
    ctx.ball_pos = state.ball->pos;
    // The opponent time field covers the field and its boundary, where every path then lies.
    if (!isInsideBoundary(setup.field, ctx.ball_pos)) {
      throw InputError(fmt::format("{}ball.pos: {},{} m is outside the field and its boundary: nothing to pass from",
                                   label, ctx.ball_pos.x(), ctx.ball_pos.y()));
    }
    if (ctx.carrier < 0) {  // our robot nearest to the ball
      double best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < ctx.n_our; ++k) {
        const double d = (ctx.our[k].pos - ctx.ball_pos).norm();
        if (!ctx.our[k].goalie && d < best) {
          best = d;
          ctx.carrier = k;
        }
      }
    }
  } else if (ctx.carrier >= 0) {
    // No ball seen: the carrier's front, along its heading.
    for (const RobotState& robot : state.robots) {
      if (robot.team == *state.ours && robot.id == ctx.our[ctx.carrier].id) {
        ctx.ball_pos = robot.pos + (setup.field.robot_radius + setup.field.ball_radius) *
                                       Vec2(std::cos(robot.orientation), std::sin(robot.orientation));
      }
    }
  } else {
    throw InputError(fmt::format("{}the state has no ball and no --carrier: nothing to pass from", label));
  }
  return ctx;
}

PassFrame makePassFrame(const PassContext& context, int threads) {
  PassFrame frame;
  frame.context_ = context;
  OpponentTimeField& f = frame.context_.opponent_time;
  const FieldGeometry& field = context.field;
  const double res = context.pass.opponent_field_res;
  const double hx = 0.5 * field.length + field.boundary_width_goal, hy = 0.5 * field.width + field.boundary_width_touch;
  f.res = res;
  f.inv_res = 1.0 / res;
  f.nx = static_cast<int>(std::ceil(2 * hx / res)) + 1;
  f.ny = static_cast<int>(std::ceil(2 * hy / res)) + 1;
  f.x_min = -0.5 * (f.nx - 1) * res;
  f.y_min = -0.5 * (f.ny - 1) * res;
  frame.values_.assign(static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny),
                       std::numeric_limits<double>::infinity());
  // reach + the node's half diagonal + half a path step (pass_context.hpp's header comment).
  const double shrink = field.robot_radius + field.ball_radius + res * std::sqrt(0.5) + 0.5 * context.pass.path_step;
  // Each opponent after its reaction delay d: at q + v·d, at speed |v|.
  const double delay = context.their_reaction_delay;
  double speeds[kMaxTeamRobots];
  Vec2 after[kMaxTeamRobots];
  for (int k = 0; k < context.n_their; ++k) {
    speeds[k] = context.their[k].vel.norm();
    after[k] = context.their[k].pos + delay * context.their[k].vel;
  }
  // The first t in [0, d] at which q + v·t is within `shrink` of g: |q − g + v·t|² = shrink²; ∞: none.
  auto duringDelay = [&](const PassRobot& r, const Vec2& g) {
    const Vec2 w = r.pos - g;
    const double c = w.squaredNorm() - shrink * shrink;
    if (c <= 0) return 0.0;
    const double a = r.vel.squaredNorm(), b = w.dot(r.vel);
    const double disc = b * b - a * c;
    if (a == 0 || disc < 0) return std::numeric_limits<double>::infinity();
    const double t = (-b - std::sqrt(disc)) / a;
    return t >= 0 && t <= delay ? t : std::numeric_limits<double>::infinity();
  };
  std::vector<double>& values = frame.values_;
  parallelFor<1>(static_cast<std::size_t>(f.ny), threads, [&](std::size_t j) {
    for (int i = 0; i < f.nx; ++i) {
      const Vec2 g(f.x_min + i * res, f.y_min + static_cast<double>(j) * res);
      double best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < context.n_their; ++k) {
        double t = delay + reachTimeLowerBound((g - after[k]).norm() - shrink, speeds[k], context.theirs);
        if (delay > 0) t = std::min(t, duringDelay(context.their[k], g));
        best = std::min(best, t);
      }
      values[j * static_cast<std::size_t>(f.nx) + static_cast<std::size_t>(i)] = best;
    }
  });
  frame.repoint();
  return frame;
}

}  // namespace ssl
