// The built-in simulator's physics parameters (sim/physics.hpp): the robot's body, dribbler and
// kicker, the ball's mass, the restitutions, the rotation and braking limits, the chip's hop model and
// the physics step. SI units: m, kg, s, rad; the robot frame R has x forward (towards the dribbler).
//
// The sim section of the parameters (core/param_section.hpp): the keys of SimParams with their units,
// rules and docs (sim_params.cpp), and its defaults, data/params/sim.json, compiled in. What lives in
// other sections is not repeated here: the robot's and the ball's radius (field: what the geometry
// packet says), v_max and a_max (robot), the ball's sliding and rolling (ball).
#pragma once

#include "ssltool/core/param_section.hpp"
#include "ssltool/model/chip_model.hpp"

namespace ssl {

/// The simulator's physics: bodies, limits, contacts, the chip model and the step.
struct SimParams {
  double robot_height = 0;           ///< a ball higher than this flies over robots [m], > 0
  double center_to_dribbler = 0;     ///< robot centre to its flat front [m], > 0, < field.robot_radius
  double dribbler_width = 0;         ///< width of the dribbler on the flat front [m], > 0, ≤ the front's chord
  double robot_mass = 0;             ///< [kg], > 0
  double ball_mass = 0;              ///< [kg], > 0
  double ball_wall_restitution = 0;  ///< of the ball on walls and goals [−], in [0, 1]
  double ball_robot_restitution = 0; ///< of the ball on robots [−], in [0, 1]
  double max_angular_speed = 0;      ///< [rad/s], > 0
  double angular_acceleration = 0;   ///< [rad/s²], > 0
  double brake_acceleration = 0;     ///< deceleration limit [m/s²], > 0, ≥ robot.a_max
  double max_kick_speed = 0;         ///< kicks are capped at this speed [m/s], > 0
  double chip_angle = 0;             ///< a chip's elevation [rad], in (0, π/2)
  double kick_reach = 0;             ///< the ball may be this far off the front and still be kicked or caught [m], > 0
  double dribbler_hold_speed = 0;    ///< a ball slower than this relative to the dribbler is caught [m/s], > 0
  double dribbler_hold_angle = 0;    ///< ... within this angle of the heading, seen from the centre [rad], > 0
  double dribbler_release_acceleration = 0;  ///< the front accelerating faster releases the ball [m/s²], > 0
  double damping_xy_first_hop = 0;   ///< chip model (model/chip_model.hpp) [−], in [0, 1]
  double damping_xy_other_hops = 0;  ///< [−], in [0, 1]
  double damping_z = 0;              ///< [−], in [0, 1]
  double min_hop_height = 0;         ///< a hop lower than this ends the flight [m], > 0
  double step = 0;                   ///< longest physics step [s], in (0, 0.005]
  double substeps = 0;               ///< Box2D steps per step, each with the drive and ball models [−], integer part, ≥ 1
  double velocity_iterations = 0;    ///< Box2D's velocity iterations [−], integer part, ≥ 1
  double position_iterations = 0;    ///< Box2D's position iterations [−], integer part, ≥ 1
  double world_scale = 0;            ///< Box2D length units per metre [−], > 0
  double wheel_front_angle = 0;      ///< the front wheels sit at ±this from the heading, CCW [rad] (sim/wheel_kinematics.hpp)
  double wheel_back_angle = 0;       ///< the back wheels at ±this [rad], > wheel_front_angle
  double wheel_distance = 0;         ///< robot centre to each wheel's contact [m], > 0
  double wheel_radius = 0;           ///< [m], > 0: grSim's wheel speeds are in rad/s
  double command_timeout = 0;        ///< serving: a robot without a command for this long stops [s], > 0

  /// The chip model's factors.
  ChipBallDamping chipDamping() const { return {damping_xy_first_hop, damping_xy_other_hops, damping_z}; }
};

/// The sim section: the keys and the defaults of SimParams.
const ParamSection<SimParams>& simParamsSection();

}  // namespace ssl
