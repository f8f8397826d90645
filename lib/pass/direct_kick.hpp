// The real-time direct pass / direct shot check (the paper's second, high-frequency call of its
// CUDA module): while the carrier rotates with the ball, where a kick now would go, and whether it
// would reach a teammate or the goal.
//
// The kick leaves after pass.kick_delay, when the heading is θ + ω·kick_delay; the ball at the
// dribbler (field.robot_radius + field.ball_radius from the centre) then moves with the rotation at
// ω·r across the heading, so the ball's direction is the heading plus atan2(ω·r, v_kick) and its
// speed √(v_kick² + (ω·r)²). A direct shot: at pass.max_flat_speed the ray crosses the goal line
// between the posts (less a ball radius) inside the widest open interval of shootValue's shadows
// (pass/pass_cells.hpp). A direct pass: for each receiver, the ray's point nearest to it (at least
// min_pass_distance out), the flat kick of passCell's rule to it; feasible when min(interception
// margin, ball time − receiver time) ≥ pass.margin_threshold. Units: m, s, rad, rad/s, field frame.
// Not modelled: chips, a kick speed other than passCell's rule.
#pragma once

#include "ssltool/core/vec2.hpp"
#include "ssltool/pass/pass_context.hpp"

namespace ssl {

struct DirectKick {
  double kick_direction = 0;    ///< where the ball would go [rad]
  Vec2 kick_from = Vec2::Zero();///< the ball at the kick [m]
  bool shot = false;            ///< a direct shot would score past every opponent's reach
  bool pass = false;            ///< a direct pass would reach `receiver`
  int receiver = -1;            ///< the receiver's id (pass)
  Vec2 receive_point = Vec2::Zero();  ///< [m] (pass)
  double margin = 0;            ///< the pass's margin [s] (pass)
};

/// The direct check for the carrier of `frame` (its context's carrier, at its position) with heading
/// `heading` [rad] and angular velocity `omega` [rad/s]. @pre the context has a carrier.
DirectKick checkDirectKick(const PassFrame& frame, double heading, double omega);

}  // namespace ssl
