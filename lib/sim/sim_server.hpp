// `ssltool sim --serve`: the built-in simulator (sim/simulation.hpp) as a server that other software
// drives over the league's UDP protocols, in real time or at a set speed.
//
// In (unicast, bound before anything runs):
//   grSim           grSim_Packet on 20011: robot commands (local or wheel velocities, flat and chip
//                   kicks, dribbler) and replacements (ball, robots; turnon false takes one off).
//                   Answered by Robots_Status of that team's robots (infrared, a flat or chip kick
//                   fired since the last status) to the packet's sender address on 30011 (blue) /
//                   30012 (yellow), after each command packet.
//   simulation      RobotControl on 10301 (blue) / 10302 (yellow): local, global or wheel velocities
//   protocol        (sim/wheel_kinematics.hpp), a kick's speed and elevation, the dribbler; answered by
//                   a RobotControlResponse to the sender (each robot's dribbler_ball_contact, the
//                   errors). SimulatorCommand on 10300: teleports of the ball and robots (present
//                   false removes one, true adds it), simulation_speed; answered by a
//                   SimulatorResponse with the errors (a SimulatorConfig is UNSUPPORTED_CONFIG).
// Out: the simulation's vision (SSL_WrapperPacket, as sim/simulation.hpp makes them) to the vision
// endpoint, 224.5.23.2:10020 by default (grSim's); the built-in referee's Referee messages, when the
// config has one, to 224.5.23.1:10003. Each message goes out when the clock reaches its receive
// time (the camera model's latency is the wire's).
//
// Clock: simulated time runs at `speed` × the wall clock (steady_clock) from the start; a
// simulation_speed from the network changes the factor from then on, 0 (or below 1e-3) pauses. The
// simulation advances in chunks and reads the sockets at least every 0.1 s of wall time; when it
// cannot keep up with the speed asked (11 v 11 at a speed beyond its own), it drops the lag beyond
// 0.25 s (SimServerStats::dropped_s) rather than fall ever further behind. Commands and teleports
// act when the server reads them (at once, unless it is behind).
// Semantics where the protocols leave a choice (ssl-facts.md §7): a command holds until the next for
// that robot or until sim.command_timeout (0.1 s, the ER-Force simulator's) passes without one; a
// RobotCommand without a move keeps the last move; without dribbler_speed the dribbler is off. A
// teleport's absent position, orientation or ball velocity keeps the current value (ER-Force), an
// absent robot velocity is 0 (the proto's default); a teleport may put a robot onto another (the
// contacts push them apart), adding one refuses an overlap; teleport_safely moves robots off the
// ball's new spot; `by_force` and `roll` are taken as plain teleports. grSim's replacement with
// turnon absent leaves a robot on or off the field as it is; its kick with kickspeedz ≥ 1 m/s is a
// chip at atan2(kickspeedz, kickspeedx), below that a flat kick (grSim's own FLAT/CHIP_KICK). A
// command for a robot not on the field is refused (INVALID_ROBOT_COMMAND over the simulation
// protocol; a note for grSim, which has no error channel).
// Hostile packets: what does not parse is counted and noted (MALFORMED_PACKET where a reply goes);
// items the decoders refuse (protocol/simulator_packets.hpp) are answered as errors, never applied;
// at most 64 datagrams a socket are read between two looks at the simulation, so a flood on one
// port stops nothing else. A send that fails (a network gone for a moment) is counted and noted.
// Notes beyond kMaxServerNotes are only counted.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>

#include "ssltool/net/udp.hpp"
#include "ssltool/sim/simulation.hpp"

namespace ssl {

/// The notes (refused packets and items) handed to on_note in one run; the rest are counted only.
inline constexpr std::uint64_t kMaxServerNotes = 20;

struct SimServerPorts {
  UdpEndpoint grsim{"", kGrSimCommandPort, ""};  ///< where grSim commands are received
  std::uint16_t grsim_blue_status_port = kGrSimBlueStatusPort;
  std::uint16_t grsim_yellow_status_port = kGrSimYellowStatusPort;
  UdpEndpoint control{"", kSimControlPort, ""};  ///< SimulatorCommand
  UdpEndpoint blue{"", kSimBluePort, ""};        ///< blue RobotControl
  UdpEndpoint yellow{"", kSimYellowPort, ""};    ///< yellow RobotControl
  UdpEndpoint vision = kGrSimVisionEndpoint;     ///< where vision is sent
  UdpEndpoint referee = kRefereeEndpoint;        ///< where referee messages are sent (referee on)
};

struct SimServerConfig {
  SimulationConfig simulation;     ///< its duration is not used
  SimServerPorts ports;
  double speed = 1;                ///< simulated seconds per wall second, in (0, kMaxSimulationSpeed]
  std::optional<double> duration;  ///< simulated seconds, in (0, 3600·24]; none: until stopped
};

struct SimServerStats {
  SimulationSummary simulation;      ///< duration: the simulated time served
  std::uint64_t grsim_packets = 0;   ///< parsed grSim_Packets
  std::uint64_t control_packets = 0; ///< parsed SimulatorCommands
  std::uint64_t robot_control_packets = 0;
  std::uint64_t malformed_packets = 0;
  std::uint64_t refused_items = 0;   ///< items refused by the decoders or by the world (no such robot, beyond the walls, an added robot's overlap)
  std::uint64_t replies = 0;         ///< status and responses sent
  std::uint64_t notes = 0;           ///< notes made (on_note had the first kMaxServerNotes)
  std::uint64_t expired_commands = 0;///< robots stopped by sim.command_timeout
  std::uint64_t send_errors = 0;     ///< vision or referee sends that failed
  double max_late_s = 0;             ///< the latest a message went out after its wall time [s]
  double dropped_s = 0;              ///< simulated time skipped to catch up with the clock [s]
};

/// What serveSimulation calls besides sending.
struct SimServerHooks {
  /// Once every port is bound, before the clock starts (e.g. to tell the user).
  std::function<void()> on_ready;
  /// A line on something refused, e.g. "grSim from 127.0.0.1:5000: not a grSim_Packet (12 bytes)".
  std::function<void(std::string_view)> on_note;
  /// Receives every message and truth as sent (e.g. to write a log), may be null.
  SimulationSink* also = nullptr;
  /// Called now and then with the simulated time [s].
  std::function<void(double)> progress;
};

/// Serves until `stop` becomes true (e.g. from a signal handler) or the duration is simulated.
/// @throws InputError for a bad placement, speed (below 1e-3 or above kMaxSimulationSpeed) or
///         duration, a bad endpoint or interface; std::system_error when a port cannot be bound (in use).
SimServerStats serveSimulation(const SimServerConfig& config, const SimPlacement& placement,
                               const std::atomic<bool>& stop, const SimServerHooks& hooks = {});

}  // namespace ssl
