// A four-wheeled omnidirectional robot's wheel speeds ⇄ its velocity in the robot frame: what the
// server needs to follow the league's wheel velocity commands (the simulation protocol's
// MoveWheelVelocity, grSim's wheel1..4) with the same drive as the velocity commands.
//
// Geometry (sim params): wheel k sits at angle φ_k from the heading, counter-clockwise, at
// sim.wheel_distance d from the centre, rolling along the tangent (−sin φ_k, cos φ_k). Its surface
// speed [m/s], positive when it turns the robot counter-clockwise, is
//     s_k = −sin φ_k · v_forward + cos φ_k · v_left + d · ω,
// grSim's inverse kinematics (robot.cpp, setSpeed) times its wheel radius. The wheels in the
// simulation protocol's order: front right (φ = −front), back right (−back), back left (+back),
// front left (+front); grSim's wheel1..4 sit at 60°, 135°, 225°, 300°: front left, back left, back
// right, front right. Four wheels over-determine three velocities: the inverse is the least-squares
// one (exact for speeds some velocity gives; the best fit for wheels that fight each other).
#pragma once

#include <array>

#include "ssltool/core/vec2.hpp"
#include "ssltool/sim/sim_params.hpp"

namespace ssl {

/// Surface speeds [m/s] of the wheels: front right, back right, back left, front left.
using WheelSpeeds = std::array<double, 4>;

struct LocalVelocity {
  Vec2 v_R = Vec2::Zero();  ///< (forward, left) [m/s]
  double omega = 0;         ///< [rad/s], CCW
};

/// The wheels' surface speeds of a robot moving at `v`.
WheelSpeeds wheelSpeedsOf(const SimParams& sim, const LocalVelocity& v);

/// The velocity whose wheel speeds are nearest `wheels` in the least-squares sense.
LocalVelocity localVelocityOf(const SimParams& sim, const WheelSpeeds& wheels);

/// grSim's wheel1..wheel4 [rad/s of the wheel] as surface speeds in the order above.
WheelSpeeds wheelSpeedsOfGrSim(const SimParams& sim, const std::array<double, 4>& wheel1_to_4_radps);

}  // namespace ssl
