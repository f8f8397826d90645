// One run of the built-in simulator: the physics (sim/physics.hpp), four cameras (sim/camera_model.hpp)
// and, optionally, the built-in referee (sim/referee.hpp), stepped together from a placement and timed
// robot commands, handing out what a team's receiver would get (ssl-vision's SSL_WrapperPackets and the
// game controller's Referee messages, encoded by protocol/league_packets.hpp) in receive order, and
// the truth at each camera capture.
//
// Time: the simulation's clock t [s] starts at 0 (the placement); a message's time is its receive
// time on that clock (a vision frame's t_receive from the camera model, a referee message's t). SI
// units and the field frame F throughout; the wire's mm are protocol's.
// The loop steps the physics to the next event: a camera capture, a command, a referee update (every
// SimulationConfig::referee_step, at most kMaxRefereeStep). At one time: commands first, then the
// referee, then the capture.
//   vision    every received frame; the ball's detections within kAirborneMatchDistance of the true
//             ball carry its height z (the camera model estimates none); the first frame of camera 0
//             captured at or after each multiple of kSimGeometryPeriod carries the geometry (field,
//             both ball models, a calibration entry a camera)
//   referee   (referee on only) every kSimRefereePeriod from t = 0 and at each command change
//   truth     at every capture (lost packets too): the physics' state, the ball's z, the referee's info
//             and the goalkeepers marked (goalie) when the referee is on
// Left out: the robots' own AI (they do what the commands say), command latency, the camera model's
// limits (sim/camera_model.hpp). Deterministic: the same config, placement and commands give the same
// messages, byte for byte.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ssltool/core/field.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/model/robot_params.hpp"
#include "ssltool/sim/camera_model.hpp"
#include "ssltool/sim/physics.hpp"
#include "ssltool/sim/referee.hpp"
#include "ssltool/sim/referee_params.hpp"
#include "ssltool/sim/sim_params.hpp"

namespace ssl {

/// Unix time of t = 0 of a simulated log [ns] (2024-07-03 09:46:40 UTC, the sample log's).
inline constexpr std::int64_t kSimEpoch_ns = 1'720'000'000'000'000'000;
inline constexpr double kSimGeometryPeriod = 3.0;   ///< [s], as ssl-vision
inline constexpr double kSimRefereePeriod = 0.1;    ///< [s], as the game controller
inline constexpr double kMaxRefereeStep = 0.01;     ///< [s]
/// A ball detection this near the true ball [m] (its noise is millimetres) is of the true ball.
inline constexpr double kAirborneMatchDistance = 0.1;
inline constexpr double kSimCameraOverlap = 0.4;    ///< [m], cameraGrid's
inline constexpr double kSimFrameRate = 75;         ///< [Hz]

/// Where everything starts, at rest but the ball.
struct SimPlacement {
  Vec2 ball_p_F = Vec2::Zero();  ///< [m]
  Vec2 ball_v_F = Vec2::Zero();  ///< [m/s]
  struct Robot {
    TeamColor team = TeamColor::kYellow;
    int id = 0;
    Vec2 p_F = Vec2::Zero();  ///< [m]
    double theta = 0;         ///< [rad]
  };
  std::vector<Robot> robots;
  std::string source;  ///< prefixes the messages about it, e.g. "--place scene.json: " (empty: none)
};

/// Both teams in kick-off formation: `per_team` robots each (ids 0.., 0 the goalkeeper on its goal
/// line), in its own half outside the centre circle, facing the other goal; the ball at the centre.
/// Blue defends −x, yellow +x (RefereeSetup's default). @pre 1 ≤ per_team ≤ 11.
SimPlacement kickoffPlacement(const FieldGeometry& field, int per_team);
/// The robots a team fields in `field`'s division: 11 on Division A's (longer than 10.5 m), else 6.
int robotsPerTeam(const FieldGeometry& field);

/// A robot command from `t` on [s].
struct TimedCommand {
  double t = 0;
  RobotRef robot;
  RobotCommand command;
  std::string source;  ///< prefixes the messages about it, e.g. "--commands c.jsonl: line 3: "
};

/// The cameras: a 2 × 2 cameraGrid (kSimCameraOverlap, kSimFrameRate), the camera model's default
/// noise and faults, `seed`.
CameraModelConfig simCameraConfig(const FieldGeometry& field, std::uint64_t seed);

struct SimulationConfig {
  SimParams sim;
  RobotParams robot;
  BallParams ball;
  FieldGeometry field;
  CameraModelConfig cameras;              ///< e.g. simCameraConfig
  std::optional<RefereeParams> referee;   ///< none: no referee, no referee messages
  RefereeSetup referee_setup;             ///< start_epoch_us is set from kSimEpoch_ns
  double duration = 10;                   ///< [s], in (0, 3600]
  double referee_step = kMaxRefereeStep;  ///< [s], in (0, kMaxRefereeStep]
};

/// One message as a receiver gets it.
struct SimMessage {
  enum class Type { kVision, kReferee };
  Type type = Type::kVision;
  double t_receive = 0;  ///< [s, simulation clock]
  bool has_geometry = false;
  std::string payload;   ///< SSL_WrapperPacket or Referee bytes
};

/// The truth at one capture.
struct SimTruth {
  WorldState state;  ///< t = capture time; referee info when the referee is on
  SimBall ball;      ///< z and vz included
};

class SimulationSink {
 public:
  virtual ~SimulationSink() = default;
  /// In receive order (referee before vision on ties, then the order of creation).
  virtual void message(const SimMessage& message) = 0;
  /// In capture order.
  virtual void truth(const SimTruth& truth) = 0;
};

struct SimulationSummary {
  double duration = 0;                 ///< [s]
  std::uint64_t captures = 0;          ///< camera frames taken (lost ones included)
  std::uint64_t vision_messages = 0;   ///< frames received
  std::uint64_t geometry_packets = 0;
  std::uint64_t referee_messages = 0;
  std::uint64_t commands = 0;          ///< robot commands applied
  bool referee = false;
  int yellow_score = 0, blue_score = 0;
  int yellow_fouls = 0, blue_fouls = 0;
  std::string stage, command;          ///< the referee's at the end (referee on)
};

/// The simulation as a stepping object, for a caller that decides what happens between events (the
/// server's robot commands and teleports as they arrive; runSimulation's timed commands). Time
/// only moves forward, through advanceTo: what the caller does between two calls happens at time().
class Simulation {
 public:
  /// `config.duration` is not used (the caller decides when to stop).
  /// @throws InputError for a placement the physics refuses (overlap, beyond the walls; the message
  ///         prefixed by placement.source and the item), a bad camera config.
  Simulation(const SimulationConfig& config, const SimPlacement& placement);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs every event before `t_s` [s] (captures, referee updates; those within 1e-9 s of it wait
  /// for the next call, so a command given at t_s comes first), steps the physics to t_s and hands
  /// `sink` the messages received before t_s. `progress(t)` at each of camera 0's captures. A t_s
  /// not after time() only hands out what is due. @pre t_s finite.
  void advanceTo(double t_s, SimulationSink& sink, const std::function<void(double)>& progress = {});
  /// advanceTo(t_s), then runs the events at t_s too and hands out every message still pending,
  /// whatever its receive time: the end of a run.
  void finish(double t_s, SimulationSink& sink, const std::function<void(double)>& progress = {});
  /// The earliest time at which something is due [s]: a capture, a referee update, or a message's
  /// receive time.
  double nextEventTime() const;
  double time() const;  ///< [s]

  /// As PhysicsWorld::setCommand, counted in the summary. @throws InputError.
  void setCommand(const RobotRef& robot, const RobotCommand& command);
  /// The physics, for teleports and robots added or removed between events.
  PhysicsWorld& world();
  const PhysicsWorld& world() const;
  /// nullptr when config.referee was none.
  const BuiltInReferee* referee() const;
  /// The counts so far (duration: time()), and the referee's state now.
  SimulationSummary summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs the simulation. `commands` sorted by t (non-decreasing; a command for a robot the placement
/// lacks is an InputError). `progress(t)` is called at each of camera 0's captures when given.
/// @throws InputError for a placement the physics refuses (overlap, beyond the walls), a duration
///         outside (0, 3600], a bad command or camera config.
SimulationSummary runSimulation(const SimulationConfig& config, const SimPlacement& placement,
                                std::span<const TimedCommand> commands, SimulationSink& sink,
                                const std::function<void(double)>& progress = {});

}  // namespace ssl
