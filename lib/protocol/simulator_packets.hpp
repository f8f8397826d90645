// A simulator's inbound and outbound league messages ⇄ ssltool's SI types: what `ssltool sim --serve`
// reads from the teams' software and sends back, so that its server loop moves plain structs only.
//
// Two protocols (ssl-facts.md §1c, §7a; lib/protocol/proto/):
// - grSim's own: grSim_Packet on UDP 20011 (robot commands: local velocity or four wheel speeds,
//   flat and chip kick speeds, dribbler on/off; a replacement of the ball and robots), answered by
//   Robots_Status on 30011 (blue) / 30012 (yellow). Already in SI units on the wire except the
//   replacement's robot direction, which is in degrees (→ rad here).
// - The league's simulation protocol: RobotControl on 10301 (blue) / 10302 (yellow) (local,
//   global or wheel velocity, a 3D kick speed and its elevation in degrees (→ rad), a dribbler speed
//   in rpm (→ rad/s)), answered by RobotControlResponse; SimulatorCommand on 10300 (teleport the ball
//   and robots, the simulation speed), answered by SimulatorResponse. Its teleports are in metres and
//   radians on the wire (ssl_simulation_control.proto); its only millimetres are the SSL_GeometryData
//   of a SimulatorConfig, which is not decoded here (SimulatorCommandPacket::has_config says one came).
//
// Frames: "local" is the robot frame R (x forward, towards the dribbler; y left), "global" the field
// frame F of ssl-vision; angles counter-clockwise, angular speeds counter-clockwise positive.
//
// A packet from the network is hostile: a payload that does not parse is nullopt; within one that
// does, each item (a robot command, a replacement, a teleport, the simulation speed) with a value that
// is not finite or outside core/bounds.hpp's limits, or an id outside 0..kMaxRobotId, is refused
// whole — left out of the result and listed in its `refused` (with the protocol's error code, for a
// simulator to answer), never clamped. Left out: SimulatorConfig (robot specs, realism, geometry),
// the feedback's `custom` Any, grSim forks' `triggermode` field, the synchronous protocol.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ssltool/core/bounds.hpp"  // kMaxDribblerSpeed_radps, kMaxKickAngle_rad, kMaxSimulationSpeed
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"  // TeamColor, kMaxRobotId

namespace ssl {

// ---------------------------------------------------------------------------------------------
// Errors (ssl_simulation_error.proto): what a simulator answers over the simulation protocol.

/// A feature a simulator may lack (SimulatorCapability; the league numbers it from 1).
enum class SimulatorCapability { kUnknown, kMoveWheelVelocity, kMoveLocalVelocity, kMoveGlobalVelocity };

/// One SimulatorError. The league fixes no list of codes; ssltool's are the constants below
/// (kSimErrorUnsupportedVelocity is the ER-Force simulator's, ssl-facts.md §7a).
struct SimulatorErrorInfo {
  std::string code;     ///< machine-readable, e.g. kSimErrorInvalidRobotCommand
  std::string message;  ///< for a human: which item, which value, which rule
  std::optional<SimulatorCapability> unsupported_capability;

  bool operator==(const SimulatorErrorInfo&) const = default;
};

inline constexpr std::string_view kSimErrorInvalidRobotCommand = "INVALID_ROBOT_COMMAND";  ///< refused by a decoder
inline constexpr std::string_view kSimErrorInvalidTeleport = "INVALID_TELEPORT";            ///< refused by a decoder
inline constexpr std::string_view kSimErrorInvalidSimulationSpeed = "INVALID_SIMULATION_SPEED";  ///< refused by a decoder
inline constexpr std::string_view kSimErrorMalformedPacket = "MALFORMED_PACKET";  ///< for a server: the payload did not parse
inline constexpr std::string_view kSimErrorUnsupportedConfig = "UNSUPPORTED_CONFIG";  ///< for a server: a SimulatorConfig
inline constexpr std::string_view kSimErrorUnsupportedVelocity = "UNSUPPORTED_VELOCITY";  ///< for a server lacking a move kind

// ---------------------------------------------------------------------------------------------
// grSim (grSim_Packet.proto, grSim_Commands.proto, grSim_Replacement.proto, grSim_Robotstatus.proto)

/// One grSim_Robot_Command.
struct GrSimRobotCommand {
  int id = 0;                   ///< 0..kMaxRobotId
  Vec2 v_R;                     ///< (veltangent forward, velnormal left) in the robot frame [m/s], |v_R| ≤ kMaxSpeed_mps
  double omega = 0;             ///< velangular [rad/s], counter-clockwise, |ω| ≤ kMaxAngularSpeed_radps
  /// wheel1..wheel4 when `wheelsspeed` is set (then v_R and omega are to be ignored, as grSim does):
  /// grSim's wheel motor speeds [rad/s] (robot.cpp: an ODE angular motor's velocity, v / wheel
  /// radius), each within ±kMaxAngularSpeed_radps; an absent wheel field is 0 as in grSim.
  std::optional<std::array<double, 4>> wheel_speeds;
  double kick_flat = 0;         ///< kickspeedx: horizontal speed along the heading [m/s], in [0, kMaxSpeed_mps]
  double kick_chip = 0;         ///< kickspeedz: vertical speed [m/s], in [0, kMaxSpeed_mps]; grSim chips at ≥ 1
  bool dribbler = false;        ///< spinner: on/off

  bool operator==(const GrSimRobotCommand&) const = default;
};

/// grSim_Commands: one team's commands.
struct GrSimCommands {
  TeamColor team = TeamColor::kBlue;     ///< isteamyellow
  std::optional<double> timestamp;       ///< [s] as sent (grSim ignores it); nullopt when not finite or |t| > kMaxTimestamp_s
  std::vector<GrSimRobotCommand> robots; ///< in packet order; refused ones left out
};

/// grSim_BallReplacement: each field that the packet leaves out keeps the ball's current value.
struct GrSimBallReplacement {
  std::optional<double> x, y;    ///< p_F [m], within kPositionRange_m
  std::optional<double> vx, vy;  ///< v_F [m/s]; the given components' norm ≤ kMaxSpeed_mps

  bool operator==(const GrSimBallReplacement&) const = default;
};

/// grSim_RobotReplacement.
struct GrSimRobotReplacement {
  TeamColor team = TeamColor::kBlue;  ///< yellowteam
  int id = 0;                         ///< 0..kMaxRobotId
  Vec2 p_F;                           ///< (x, y) [m], each within kPositionRange_m
  double theta_F = 0;                 ///< dir, converted from degrees [rad], wrapped to (-π, π]
  std::optional<bool> turn_on;        ///< turnon: false takes the robot off the field; absent: as it is

  bool operator==(const GrSimRobotReplacement&) const = default;
};

/// grSim_Replacement.
struct GrSimReplacement {
  std::optional<GrSimBallReplacement> ball;   ///< nullopt when absent or refused
  std::vector<GrSimRobotReplacement> robots;  ///< refused ones left out
};

/// One decoded grSim_Packet.
struct GrSimPacket {
  std::optional<GrSimCommands> commands;
  std::optional<GrSimReplacement> replacement;
  /// What was refused (a command or replacement with an id out of range or a value not finite or
  /// out of bounds), one line each for the server's log: grSim has no error channel.
  std::vector<std::string> refused;
};

/// @return nullopt when `payload` is not a grSim_Packet (its required fields included).
std::optional<GrSimPacket> decodeGrSimPacket(std::string_view payload);

/// One Robot_Status of grSim's feedback.
struct GrSimRobotStatus {
  int id = 0;              ///< 0..kMaxRobotId
  bool infrared = false;   ///< the ball is at the dribbler (break beam)
  bool flat_kick = false;  ///< a flat kick was executed
  bool chip_kick = false;  ///< a chip kick was executed

  bool operator==(const GrSimRobotStatus&) const = default;
};

/// The Robots_Status packet grSim sends back to a team's command sender (30011 blue, 30012 yellow).
/// @throws InputError when an id is outside 0..kMaxRobotId.
std::string encodeRobotsStatus(const std::vector<GrSimRobotStatus>& robots);

// ---------------------------------------------------------------------------------------------
// The simulation protocol's robot control (ssl_simulation_robot_control.proto,
// ssl_simulation_robot_feedback.proto). The team is the port's (10301 blue, 10302 yellow).

/// MoveLocalVelocity: in the robot frame.
struct SimLocalVelocity {
  double forward = 0;  ///< towards the dribbler [m/s]
  double left = 0;     ///< [m/s]; |(forward, left)| ≤ kMaxSpeed_mps
  double angular = 0;  ///< [rad/s], counter-clockwise, |ω| ≤ kMaxAngularSpeed_radps
  bool operator==(const SimLocalVelocity&) const = default;
};
/// MoveGlobalVelocity: in the field frame.
struct SimGlobalVelocity {
  Vec2 v_F;            ///< (vel_x, vel_y) [m/s], |v_F| ≤ kMaxSpeed_mps
  double angular = 0;  ///< vel_angular [rad/s], |ω| ≤ kMaxAngularSpeed_radps
  bool operator==(const SimGlobalVelocity&) const = default;
};
/// MoveWheelVelocity: wheel surface speeds [m/s], each within ±kMaxSpeed_mps.
struct SimWheelVelocity {
  double front_right = 0, back_right = 0, back_left = 0, front_left = 0;
  bool operator==(const SimWheelVelocity&) const = default;
};
using SimMoveCommand = std::variant<SimLocalVelocity, SimGlobalVelocity, SimWheelVelocity>;

/// One RobotCommand.
struct SimRobotCommand {
  int id = 0;                            ///< 0..kMaxRobotId
  std::optional<SimMoveCommand> move;    ///< nullopt when the packet has no move_command (or one without a case)
  std::optional<double> kick_speed;      ///< the absolute 3D speed of a kick [m/s], in [0, kMaxSpeed_mps]
  /// The kick's elevation [rad] (the wire's degrees converted), in [0, kMaxKickAngle_rad]; 0 (the
  /// proto's default) is a flat kick. Horizontal speed kick_speed·cos, vertical kick_speed·sin.
  double kick_angle = 0;
  /// [rad/s] (the wire's rpm converted: × 2π/60), |ω| ≤ kMaxDribblerSpeed_radps; nullopt: not sent.
  std::optional<double> dribbler_speed;

  bool operator==(const SimRobotCommand&) const = default;
};

/// One decoded RobotControl.
struct SimRobotControl {
  std::vector<SimRobotCommand> commands;    ///< in packet order; refused ones left out
  std::vector<SimulatorErrorInfo> refused;  ///< one kSimErrorInvalidRobotCommand each
};

/// @return nullopt when `payload` is not a RobotControl (its required fields included).
std::optional<SimRobotControl> decodeRobotControl(std::string_view payload);

/// One RobotFeedback.
struct SimRobotFeedback {
  TeamColor team = TeamColor::kBlue;
  int id = 0;                                  ///< 0..kMaxRobotId
  std::optional<bool> dribbler_ball_contact;   ///< the ball touches the dribbler; nullopt: not sent

  bool operator==(const SimRobotFeedback&) const = default;
};

/// A RobotControlResponse: the errors (e.g. SimRobotControl::refused) and each robot's feedback.
/// @throws InputError when a feedback's id is outside 0..kMaxRobotId.
std::string encodeRobotControlResponse(const std::vector<SimRobotFeedback>& feedback,
                                       const std::vector<SimulatorErrorInfo>& errors = {});

// ---------------------------------------------------------------------------------------------
// The simulation protocol's control (ssl_simulation_control.proto, port 10300).

/// TeleportBall: each position or velocity field the packet leaves out is nullopt (ER-Force keeps
/// the current value; grSim takes 0).
struct SimTeleportBall {
  std::optional<double> x, y, z;     ///< p_F [m] (the wire's metres), each within kPositionRange_m
  std::optional<double> vx, vy, vz;  ///< [m/s]; the given components' norm ≤ kMaxSpeed_mps
  bool teleport_safely = false;      ///< move robots out of the way (and stop nearby ones)
  bool roll = false;                 ///< set the spin so that the ball rolls
  bool by_force = false;             ///< push the ball there instead of teleporting it

  bool operator==(const SimTeleportBall&) const = default;
};

/// TeleportRobot. The velocities' proto default is 0: an absent one is nullopt here, 0 to a
/// simulator that follows the proto.
struct SimTeleportRobot {
  TeamColor team = TeamColor::kBlue;  ///< RobotId.team (UNKNOWN or absent is refused)
  int id = 0;                         ///< RobotId.id, 0..kMaxRobotId (absent is refused)
  std::optional<double> x, y;         ///< p_F [m], each within kPositionRange_m
  std::optional<double> orientation;  ///< theta_F [rad], counter-clockwise from +x, within kAngleRange_rad
  std::optional<double> v_x, v_y;     ///< v_F [m/s]; the given components' norm ≤ kMaxSpeed_mps
  std::optional<double> v_angular;    ///< [rad/s], |ω| ≤ kMaxAngularSpeed_radps
  std::optional<bool> present;        ///< true: add the robot if missing; false: remove it
  bool by_force = false;              ///< drive the robot there instead of teleporting it

  bool operator==(const SimTeleportRobot&) const = default;
};

/// One decoded SimulatorCommand.
struct SimulatorCommandPacket {
  std::optional<SimTeleportBall> teleport_ball;    ///< nullopt when absent or refused
  std::vector<SimTeleportRobot> teleport_robots;   ///< refused ones left out
  std::optional<double> simulation_speed;          ///< factor in [0, kMaxSimulationSpeed]; nullopt when absent or refused
  bool has_config = false;                         ///< a SimulatorConfig came (not decoded)
  std::vector<SimulatorErrorInfo> refused;         ///< kSimErrorInvalidTeleport / kSimErrorInvalidSimulationSpeed
};

/// @return nullopt when `payload` is not a SimulatorCommand (its required fields included).
std::optional<SimulatorCommandPacket> decodeSimulatorCommand(std::string_view payload);

/// A SimulatorResponse carrying `errors`.
std::string encodeSimulatorResponse(const std::vector<SimulatorErrorInfo>& errors);

// ---------------------------------------------------------------------------------------------
// The client's side (what a team's software sends a simulator and reads back: run-ai on the
// network, issue #20; tools and tests): the same types, the other way. An encoder refuses what no
// decoder above would take (an id outside 0..kMaxRobotId, a value not finite or out of its bounds):
// InputError naming the item, e.g. "robot_commands[2]: kick_speed: ...".

/// A grSim_Packet carrying `commands` (timestamp 0 when none).
std::string encodeGrSimCommands(const GrSimCommands& commands);

/// A RobotControl carrying `commands` (the team is the port's it is sent to).
std::string encodeRobotControl(const std::vector<SimRobotCommand>& commands);

/// A SimulatorCommand with the teleports and the simulation speed of `command` (has_config and
/// refused are ignored).
std::string encodeSimulatorCommand(const SimulatorCommandPacket& command);

/// grSim's Robots_Status; nullopt when the payload is not one or an id is outside 0..kMaxRobotId.
std::optional<std::vector<GrSimRobotStatus>> decodeRobotsStatus(std::string_view payload);

/// A RobotControlResponse as read back.
struct SimRobotControlResponse {
  std::vector<SimRobotFeedback> feedback;
  std::vector<SimulatorErrorInfo> errors;
};

/// nullopt when the payload is not a RobotControlResponse or a feedback's id is outside 0..kMaxRobotId.
std::optional<SimRobotControlResponse> decodeRobotControlResponse(std::string_view payload);

/// The errors of a SimulatorResponse; nullopt when the payload is not one.
std::optional<std::vector<SimulatorErrorInfo>> decodeSimulatorResponse(std::string_view payload);

}  // namespace ssl
