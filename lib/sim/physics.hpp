// The built-in simulator's physics: robots and the ball on the field, with the field walls and the
// goals, stepped deterministically on Box2D (planar rigid-body contacts) plus the league's ball
// models, which this world applies itself.
//
// Units SI (m, s, rad, kg), positions and velocities in the field frame F (core/vec2.hpp); a robot's
// local frame R has x forward (its heading, towards the dribbler) and y to its left.
//   - Robots: a field.robot_radius circle cut by the flat front at sim.center_to_dribbler (Box2D
//     polygons), dynamic bodies whose velocity the drive sets each step from the command, limited by
//     robot.v_max, robot.a_max (speeding up), sim.brake_acceleration (slowing down), and the angular
//     limits; contacts then push them apart.
//   - The ball on the ground: the two-phase model (model/ball_model.hpp: sliding, then rolling from
//     k_switch × the speed it had after its last kick or contact), integrated exactly within each
//     step; restitution on walls and robots (sim params). In the air (a chip): ballistic z with
//     g = 9.81 m/s² and the fixed-loss hop model (model/chip_model.hpp); while its lowest point is
//     above sim.robot_height it passes over robots. z is the height of the ball's lowest point.
//   - Kicks: along the heading, from the ball at the front within sim.kick_reach and the dribbler's
//     width, capped at sim.max_kick_speed, added to the front's velocity; a chip leaves at
//     sim.chip_angle. The dribbler holds a ball caught at the front (relative speed and bearing within
//     the sim thresholds) until a kick, the dribbler off, or the front accelerating beyond
//     sim.dribbler_release_acceleration.
// Box2D works in units of sim.world_scale per metre (its 5 mm slop becomes 0.5 mm at the default 10)
// and in single precision: positions are exact to about a micrometre. A step runs on Box2D only
// where a contact may act within it (two bodies, or a body and a wall, closer than their travel in
// the step plus a centimetre); in the others every body moves exactly as its drive or the ball
// model sets it, in double precision, and Box2D's bodies are moved there before its next step.
// Not modelled: spin and curved balls, the ball's height against walls and goals (they stop a flying
// ball as they stop a rolling one: no crossbar), robots tipping, wheel slip, command latency.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/sim/robot_contact.hpp"
#include "ssltool/sim/sim_params.hpp"

namespace ssl {

/// A kick, fired once when the ball is at the front.
struct KickCommand {
  double speed_mps = 0;  ///< ≥ 0 (a chip's: the speed along its elevation), capped at sim.max_kick_speed
  bool chip = false;     ///< a chip leaves at its elevation above the ground
  /// A chip's elevation [rad], in (0, π/2); none: sim.chip_angle (the league's protocols give one).
  std::optional<double> elevation_rad;
};

/// What a robot is told; it holds until replaced.
struct RobotCommand {
  enum class Frame { kLocal, kGlobal };
  Frame frame = Frame::kLocal;
  Vec2 velocity = Vec2::Zero();      ///< kLocal: (forward, left) in R; kGlobal: in F [m/s]
  double angular_velocity = 0;       ///< [rad/s], CCW
  std::optional<KickCommand> kick;   ///< armed until it fires once
  bool dribbler = false;
};

/// The ball: on the ground when z == 0.
struct SimBall {
  Vec2 p_F = Vec2::Zero();  ///< centre [m]
  Vec2 v_F = Vec2::Zero();  ///< [m/s]
  double z = 0;             ///< height of its lowest point above the ground [m], ≥ 0
  double vz = 0;            ///< [m/s], upwards
};

struct SimRobot {
  TeamColor team = TeamColor::kYellow;
  int id = 0;
  Vec2 p_F = Vec2::Zero();  ///< centre [m]
  Vec2 v_F = Vec2::Zero();  ///< [m/s]
  double theta = 0;         ///< heading [rad], in (−π, π]
  double omega = 0;         ///< [rad/s]
  bool holds_ball = false;  ///< its dribbler holds the ball
  /// The ball touches the flat front within the dribbler's width (kick_reach allowed): grSim's
  /// infrared, the simulation protocol's dribbler_ball_contact. True while holding it.
  bool ball_at_dribbler = false;
  std::uint64_t flat_kicks = 0;  ///< kicks fired since the robot was added
  std::uint64_t chip_kicks = 0;
};

/// The last robot that touched the ball (a contact, a kick, or holding it), and when.
struct Touch {
  TeamColor team = TeamColor::kYellow;
  int id = 0;
  double t = 0;  ///< [s], the world's time()
};

/// The simulated field. Deterministic: the same calls in the same order give byte-identical states.
class PhysicsWorld {
 public:
  /// @throws InputError when the sections disagree: sim.center_to_dribbler not below field.robot_radius,
  ///         sim.dribbler_width wider than the flat front, sim.brake_acceleration below robot.a_max.
  PhysicsWorld(const SimParams& sim, const RobotParams& robot, const BallParams& ball, const FieldGeometry& field);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;

  /// A robot at rest. @throws InputError when the team already has `id`, `id` is outside
  /// 0..kMaxRobotId, the robot would overlap another (their circles) or a goal, or reach beyond the
  /// field walls, or a value is not finite.
  void addRobot(TeamColor team, int id, const Vec2& p_F, double theta);
  /// @throws InputError when there is no such robot.
  void removeRobot(TeamColor team, int id);
  /// Moves a robot (no overlap check: the contacts push it out). @throws InputError when there is no
  /// such robot or a value is not finite or it would reach beyond the field walls.
  void teleportRobot(TeamColor team, int id, const Vec2& p_F, double theta, const Vec2& v_F = Vec2::Zero(),
                     double omega = 0);
  /// Moves the ball (released by any dribbler; a ball above the ground flies). @throws InputError when
  /// it would reach beyond the field walls, z < 0, or a value is not finite.
  void teleportBall(const Vec2& p_F, const Vec2& v_F, double z = 0, double vz = 0);
  /// @throws InputError when there is no such robot or a value is not finite, or the kick speed is < 0.
  void setCommand(TeamColor team, int id, const RobotCommand& command);

  /// Advances by `dt_s` ≥ 0, in equal steps of at most sim.step. @pre dt_s finite, ≥ 0.
  void step(double dt_s);

  double time() const;
  SimBall ball() const;
  /// Every robot, in the order they were added.
  std::vector<SimRobot> robots() const;
  std::optional<Touch> lastTouch() const;
  /// The robots that pushed the ball or held it during the last step(), each once, in the order they
  /// first did (what the referee's RefereeObservation::ball_contacts takes).
  std::vector<RobotRef> ballContacts() const;
  /// The robot-robot contacts that began during the last step(), each once a step, with the robots'
  /// velocities of the Box2D step in which they began (before its contact impulses).
  std::vector<RobotContact> contactsBegun() const;
  /// The true state at time(): ball and robots (the ball's z is left out: see ball()).
  WorldState truth() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ssl
