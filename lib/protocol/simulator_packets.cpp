#include "ssltool/protocol/simulator_packets.hpp"

#include <cmath>
#include <cstddef>

#include <fmt/format.h>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/protocol/parse_message.hpp"
#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"

namespace ssl {
namespace {

constexpr double kRadpsPerRpm = 2.0 * kPi / 60.0;
/// A kick's elevation on the wire [deg]: flat (0) to straight up (90); kMaxKickAngle_rad in degrees.
constexpr Range kKickAngleRange_deg{0.0, kMaxKickAngle_rad / kDeg};
constexpr Range kKickSpeedRange_mps{0.0, kMaxSpeed_mps};
constexpr Range kDribblerSpeedRange_radps{-kMaxDribblerSpeed_radps, kMaxDribblerSpeed_radps};
constexpr Range kSimulationSpeedRange{0.0, kMaxSimulationSpeed};
constexpr Range kTimestampRange_s{-kMaxTimestamp_s, kMaxTimestamp_s};

/// The first broken rule of one item of a packet: each check after the first failure is skipped,
/// so that `failure()` names the first field that is not finite or out of bounds.
class ItemCheck {
 public:
  explicit ItemCheck(std::string item) : item_(std::move(item)) {}

  void range(double value, const Range& range, std::string_view unit, std::string_view name) {
    if (failed_ || range.contains(value)) return;
    fail(fmt::format("{}: {}", name, rangeMessage(value, range, unit)));
  }
  /// The norm of a velocity's components (absent ones 0) within kMaxSpeed_mps.
  void speed(double vx, double vy, double vz, std::string_view name) {
    if (failed_) return;
    if (!std::isfinite(vx) || !std::isfinite(vy) || !std::isfinite(vz)) {
      fail(fmt::format("{}: expected finite components, got {},{},{}", name, vx, vy, vz));
    } else if (const double s = std::sqrt(vx * vx + vy * vy + vz * vz); !(s <= kMaxSpeed_mps)) {
      fail(fmt::format("{}: {} m/s is faster than {} m/s", name, s, kMaxSpeed_mps));
    }
  }
  void robotId(std::uint64_t id) {
    if (failed_ || id <= static_cast<std::uint64_t>(kMaxRobotId)) return;
    fail(fmt::format("id: expected 0..{}, got {}", kMaxRobotId, id));
  }
  void fail(std::string rule) {
    if (failed_) return;
    failed_ = true;
    failure_ = fmt::format("{}: {}", item_, rule);
  }

  bool ok() const { return !failed_; }
  const std::string& failure() const { return failure_; }

 private:
  std::string item_;
  bool failed_ = false;
  std::string failure_;
};

std::optional<double> given(bool has, float value) {
  return has ? std::optional<double>(static_cast<double>(value)) : std::nullopt;
}
std::optional<double> given(bool has, double value) { return has ? std::optional<double>(value) : std::nullopt; }
double orZero(const std::optional<double>& v) { return v.value_or(0.0); }
void checkPosition(ItemCheck& check, const std::optional<double>& v, std::string_view name) {
  if (v) check.range(*v, kPositionRange_m, "m", name);
}

// grSim ------------------------------------------------------------------------------------------

std::optional<GrSimRobotCommand> robotCommandOf(const grSim_Robot_Command& c, ItemCheck& check) {
  check.robotId(c.id());
  GrSimRobotCommand out;
  out.v_R = Vec2(c.veltangent(), c.velnormal());
  out.omega = c.velangular();
  check.speed(out.v_R.x(), out.v_R.y(), 0.0, "veltangent,velnormal");
  check.range(out.omega, kAngularSpeedRange_radps, "rad/s", "velangular");
  if (c.wheelsspeed()) {
    out.wheel_speeds = std::array<double, 4>{c.wheel1(), c.wheel2(), c.wheel3(), c.wheel4()};
    static constexpr const char* kNames[] = {"wheel1", "wheel2", "wheel3", "wheel4"};
    for (std::size_t i = 0; i < 4; ++i) check.range((*out.wheel_speeds)[i], kAngularSpeedRange_radps, "rad/s", kNames[i]);
  }
  out.kick_flat = c.kickspeedx();
  out.kick_chip = c.kickspeedz();
  check.range(out.kick_flat, kKickSpeedRange_mps, "m/s", "kickspeedx");
  check.range(out.kick_chip, kKickSpeedRange_mps, "m/s", "kickspeedz");
  out.dribbler = c.spinner();
  if (!check.ok()) return std::nullopt;
  out.id = static_cast<int>(c.id());
  return out;
}

std::optional<GrSimBallReplacement> ballReplacementOf(const grSim_BallReplacement& b, ItemCheck& check) {
  GrSimBallReplacement out;
  out.x = given(b.has_x(), b.x());
  out.y = given(b.has_y(), b.y());
  out.vx = given(b.has_vx(), b.vx());
  out.vy = given(b.has_vy(), b.vy());
  checkPosition(check, out.x, "x");
  checkPosition(check, out.y, "y");
  check.speed(orZero(out.vx), orZero(out.vy), 0.0, "vx,vy");
  if (!check.ok()) return std::nullopt;
  return out;
}

std::optional<GrSimRobotReplacement> robotReplacementOf(const grSim_RobotReplacement& r, ItemCheck& check) {
  check.robotId(r.id());
  check.range(r.x(), kPositionRange_m, "m", "x");
  check.range(r.y(), kPositionRange_m, "m", "y");
  check.range(r.dir(), Range{kAngleRange_rad.lo / kDeg, kAngleRange_rad.hi / kDeg}, "deg",
              "dir");
  if (!check.ok()) return std::nullopt;
  GrSimRobotReplacement out;
  out.team = r.yellowteam() ? TeamColor::kYellow : TeamColor::kBlue;
  out.id = static_cast<int>(r.id());
  out.p_F = Vec2(r.x(), r.y());
  out.theta_F = wrapAngle(r.dir() * kDeg);
  if (r.has_turnon()) out.turn_on = r.turnon();
  return out;
}

// The simulation protocol ------------------------------------------------------------------------

std::optional<SimMoveCommand> moveOf(const RobotMoveCommand& m, ItemCheck& check) {
  switch (m.command_case()) {
    case RobotMoveCommand::kLocalVelocity: {
      const MoveLocalVelocity& v = m.local_velocity();
      SimLocalVelocity out{v.forward(), v.left(), v.angular()};
      check.speed(out.forward, out.left, 0.0, "local_velocity forward,left");
      check.range(out.angular, kAngularSpeedRange_radps, "rad/s", "local_velocity angular");
      return out;
    }
    case RobotMoveCommand::kGlobalVelocity: {
      const MoveGlobalVelocity& v = m.global_velocity();
      SimGlobalVelocity out{Vec2(v.vel_x(), v.vel_y()), v.vel_angular()};
      check.speed(out.v_F.x(), out.v_F.y(), 0.0, "global_velocity vel_x,vel_y");
      check.range(out.angular, kAngularSpeedRange_radps, "rad/s", "global_velocity vel_angular");
      return out;
    }
    case RobotMoveCommand::kWheelVelocity: {
      const MoveWheelVelocity& v = m.wheel_velocity();
      SimWheelVelocity out{v.front_right(), v.back_right(), v.back_left(), v.front_left()};
      check.range(out.front_right, kVelocityRange_mps, "m/s", "wheel_velocity front_right");
      check.range(out.back_right, kVelocityRange_mps, "m/s", "wheel_velocity back_right");
      check.range(out.back_left, kVelocityRange_mps, "m/s", "wheel_velocity back_left");
      check.range(out.front_left, kVelocityRange_mps, "m/s", "wheel_velocity front_left");
      return out;
    }
    case RobotMoveCommand::COMMAND_NOT_SET:
      break;
  }
  return std::nullopt;
}

std::optional<SimRobotCommand> simRobotCommandOf(const RobotCommand& c, ItemCheck& check) {
  check.robotId(c.id());
  SimRobotCommand out;
  if (c.has_move_command()) out.move = moveOf(c.move_command(), check);
  if (c.has_kick_speed()) {
    out.kick_speed = c.kick_speed();
    check.range(*out.kick_speed, kKickSpeedRange_mps, "m/s", "kick_speed");
  }
  const double kick_angle_deg = c.kick_angle();  // the proto's default 0 when absent
  check.range(kick_angle_deg, kKickAngleRange_deg, "deg", "kick_angle");
  out.kick_angle = kick_angle_deg * kDeg;
  if (c.has_dribbler_speed()) {
    out.dribbler_speed = static_cast<double>(c.dribbler_speed()) * kRadpsPerRpm;
    check.range(*out.dribbler_speed, kDribblerSpeedRange_radps, "rad/s", "dribbler_speed (rpm as rad/s)");
  }
  if (!check.ok()) return std::nullopt;
  out.id = static_cast<int>(c.id());
  return out;
}

std::optional<SimTeleportBall> teleportBallOf(const TeleportBall& b, ItemCheck& check) {
  SimTeleportBall out;
  out.x = given(b.has_x(), b.x());
  out.y = given(b.has_y(), b.y());
  out.z = given(b.has_z(), b.z());
  out.vx = given(b.has_vx(), b.vx());
  out.vy = given(b.has_vy(), b.vy());
  out.vz = given(b.has_vz(), b.vz());
  checkPosition(check, out.x, "x");
  checkPosition(check, out.y, "y");
  checkPosition(check, out.z, "z");
  check.speed(orZero(out.vx), orZero(out.vy), orZero(out.vz), "vx,vy,vz");
  out.teleport_safely = b.teleport_safely();
  out.roll = b.roll();
  out.by_force = b.by_force();
  if (!check.ok()) return std::nullopt;
  return out;
}

std::optional<SimTeleportRobot> teleportRobotOf(const TeleportRobot& r, ItemCheck& check) {
  SimTeleportRobot out;
  if (!r.id().has_id()) check.fail("id: missing");
  check.robotId(r.id().id());
  if (!r.id().has_team() || r.id().team() == Team::UNKNOWN) check.fail("team: expected YELLOW or BLUE");
  out.team = r.id().team() == Team::YELLOW ? TeamColor::kYellow : TeamColor::kBlue;
  out.x = given(r.has_x(), r.x());
  out.y = given(r.has_y(), r.y());
  out.orientation = given(r.has_orientation(), r.orientation());
  out.v_x = given(r.has_v_x(), r.v_x());
  out.v_y = given(r.has_v_y(), r.v_y());
  out.v_angular = given(r.has_v_angular(), r.v_angular());
  checkPosition(check, out.x, "x");
  checkPosition(check, out.y, "y");
  if (out.orientation) check.range(*out.orientation, kAngleRange_rad, "rad", "orientation");
  check.speed(orZero(out.v_x), orZero(out.v_y), 0.0, "v_x,v_y");
  if (out.v_angular) check.range(*out.v_angular, kAngularSpeedRange_radps, "rad/s", "v_angular");
  if (r.has_present()) out.present = r.present();
  out.by_force = r.by_force();
  if (!check.ok()) return std::nullopt;
  out.id = static_cast<int>(r.id().id());
  return out;
}

SimulatorErrorInfo refusal(std::string_view code, const ItemCheck& check) {
  return SimulatorErrorInfo{std::string(code), check.failure(), std::nullopt};
}

void addErrors(const std::vector<SimulatorErrorInfo>& errors,
               google::protobuf::RepeatedPtrField<SimulatorError>& out) {
  for (const SimulatorErrorInfo& e : errors) {
    SimulatorError& w = *out.Add();
    w.set_code(e.code);
    w.set_message(e.message);
    if (e.unsupported_capability) {
      switch (*e.unsupported_capability) {
        case SimulatorCapability::kUnknown:
          w.set_unsupported_capability(SIMULATOR_CAPABILITY_UNKNOWN);
          break;
        case SimulatorCapability::kMoveWheelVelocity:
          w.set_unsupported_capability(SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY);
          break;
        case SimulatorCapability::kMoveLocalVelocity:
          w.set_unsupported_capability(SIMULATOR_CAPABILITY_MOVE_LOCAL_VELOCITY);
          break;
        case SimulatorCapability::kMoveGlobalVelocity:
          w.set_unsupported_capability(SIMULATOR_CAPABILITY_MOVE_GLOBAL_VELOCITY);
          break;
      }
    }
  }
}

void requireRobotId(int id, std::string_view what) {
  if (id < 0 || id > kMaxRobotId) throw InputError(fmt::format("{}: robot id {} outside 0..{}", what, id, kMaxRobotId));
}

}  // namespace

std::optional<GrSimPacket> decodeGrSimPacket(std::string_view payload) {
  grSim_Packet wire;
  if (!parseWhole(wire, payload)) return std::nullopt;
  GrSimPacket out;
  if (wire.has_commands()) {
    const grSim_Commands& c = wire.commands();
    GrSimCommands& commands = out.commands.emplace();
    commands.team = c.isteamyellow() ? TeamColor::kYellow : TeamColor::kBlue;
    if (kTimestampRange_s.contains(c.timestamp())) commands.timestamp = c.timestamp();
    for (int i = 0; i < c.robot_commands_size(); ++i) {
      ItemCheck check(fmt::format("robot_commands[{}]", i));
      if (auto command = robotCommandOf(c.robot_commands(i), check)) {
        commands.robots.push_back(*command);
      } else {
        out.refused.push_back(check.failure());
      }
    }
  }
  if (wire.has_replacement()) {
    const grSim_Replacement& r = wire.replacement();
    GrSimReplacement& replacement = out.replacement.emplace();
    if (r.has_ball()) {
      ItemCheck check("replacement ball");
      replacement.ball = ballReplacementOf(r.ball(), check);
      if (!check.ok()) out.refused.push_back(check.failure());
    }
    for (int i = 0; i < r.robots_size(); ++i) {
      ItemCheck check(fmt::format("replacement robots[{}]", i));
      if (auto robot = robotReplacementOf(r.robots(i), check)) {
        replacement.robots.push_back(*robot);
      } else {
        out.refused.push_back(check.failure());
      }
    }
  }
  return out;
}

std::string encodeRobotsStatus(const std::vector<GrSimRobotStatus>& robots) {
  Robots_Status wire;
  for (const GrSimRobotStatus& r : robots) {
    requireRobotId(r.id, "Robots_Status");
    Robot_Status& s = *wire.add_robots_status();
    s.set_robot_id(r.id);
    s.set_infrared(r.infrared);
    s.set_flat_kick(r.flat_kick);
    s.set_chip_kick(r.chip_kick);
  }
  return wire.SerializeAsString();
}

std::optional<SimRobotControl> decodeRobotControl(std::string_view payload) {
  RobotControl wire;
  if (!parseWhole(wire, payload)) return std::nullopt;
  SimRobotControl out;
  for (int i = 0; i < wire.robot_commands_size(); ++i) {
    ItemCheck check(fmt::format("robot_commands[{}]", i));
    if (auto command = simRobotCommandOf(wire.robot_commands(i), check)) {
      out.commands.push_back(*command);
    } else {
      out.refused.push_back(refusal(kSimErrorInvalidRobotCommand, check));
    }
  }
  return out;
}

std::string encodeRobotControlResponse(const std::vector<SimRobotFeedback>& feedback,
                                       const std::vector<SimulatorErrorInfo>& errors) {
  RobotControlResponse wire;
  addErrors(errors, *wire.mutable_errors());
  for (const SimRobotFeedback& f : feedback) {
    requireRobotId(f.id, "RobotControlResponse");
    RobotFeedback& w = *wire.add_feedback();
    w.mutable_id()->set_id(static_cast<std::uint32_t>(f.id));
    w.mutable_id()->set_team(f.team == TeamColor::kYellow ? Team::YELLOW : Team::BLUE);
    if (f.dribbler_ball_contact) w.set_dribbler_ball_contact(*f.dribbler_ball_contact);
  }
  return wire.SerializeAsString();
}

std::optional<SimulatorCommandPacket> decodeSimulatorCommand(std::string_view payload) {
  SimulatorCommand wire;
  if (!parseWhole(wire, payload)) return std::nullopt;
  SimulatorCommandPacket out;
  out.has_config = wire.has_config();
  if (!wire.has_control()) return out;
  const SimulatorControl& c = wire.control();
  if (c.has_teleport_ball()) {
    ItemCheck check("teleport_ball");
    out.teleport_ball = teleportBallOf(c.teleport_ball(), check);
    if (!check.ok()) out.refused.push_back(refusal(kSimErrorInvalidTeleport, check));
  }
  for (int i = 0; i < c.teleport_robot_size(); ++i) {
    ItemCheck check(fmt::format("teleport_robot[{}]", i));
    if (auto robot = teleportRobotOf(c.teleport_robot(i), check)) {
      out.teleport_robots.push_back(*robot);
    } else {
      out.refused.push_back(refusal(kSimErrorInvalidTeleport, check));
    }
  }
  if (c.has_simulation_speed()) {
    ItemCheck check("simulation_speed");
    check.range(c.simulation_speed(), kSimulationSpeedRange, "", "factor");
    if (check.ok()) {
      out.simulation_speed = c.simulation_speed();
    } else {
      out.refused.push_back(refusal(kSimErrorInvalidSimulationSpeed, check));
    }
  }
  return out;
}

std::string encodeSimulatorResponse(const std::vector<SimulatorErrorInfo>& errors) {
  SimulatorResponse wire;
  addErrors(errors, *wire.mutable_errors());
  return wire.SerializeAsString();
}

// -- the client's side --

namespace {

void refuseIf(const ItemCheck& check) {
  if (!check.ok()) throw InputError(check.failure());
}

std::vector<SimulatorErrorInfo> errorsOf(const google::protobuf::RepeatedPtrField<SimulatorError>& wire) {
  std::vector<SimulatorErrorInfo> out;
  for (const SimulatorError& e : wire) {
    SimulatorErrorInfo info{e.code(), e.message(), std::nullopt};
    if (e.has_unsupported_capability()) {
      switch (e.unsupported_capability()) {
        case SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY:
          info.unsupported_capability = SimulatorCapability::kMoveWheelVelocity;
          break;
        case SIMULATOR_CAPABILITY_MOVE_LOCAL_VELOCITY:
          info.unsupported_capability = SimulatorCapability::kMoveLocalVelocity;
          break;
        case SIMULATOR_CAPABILITY_MOVE_GLOBAL_VELOCITY:
          info.unsupported_capability = SimulatorCapability::kMoveGlobalVelocity;
          break;
        default:
          info.unsupported_capability = SimulatorCapability::kUnknown;
          break;
      }
    }
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace

std::string encodeGrSimCommands(const GrSimCommands& commands) {
  grSim_Packet packet;
  grSim_Commands& wire = *packet.mutable_commands();
  const double timestamp = commands.timestamp.value_or(0.0);
  ItemCheck stamp("grSim_Commands");
  stamp.range(timestamp, kTimestampRange_s, "s", "timestamp");
  refuseIf(stamp);
  wire.set_timestamp(timestamp);
  wire.set_isteamyellow(commands.team == TeamColor::kYellow);
  for (std::size_t i = 0; i < commands.robots.size(); ++i) {
    const GrSimRobotCommand& c = commands.robots[i];
    ItemCheck check(fmt::format("robot_commands[{}]", i));
    check.robotId(c.id < 0 ? std::uint64_t{kMaxRobotId} + 1 : static_cast<std::uint64_t>(c.id));
    check.speed(c.v_R.x(), c.v_R.y(), 0.0, "veltangent,velnormal");
    check.range(c.omega, kAngularSpeedRange_radps, "rad/s", "velangular");
    check.range(c.kick_flat, kKickSpeedRange_mps, "m/s", "kickspeedx");
    check.range(c.kick_chip, kKickSpeedRange_mps, "m/s", "kickspeedz");
    if (c.wheel_speeds) {
      for (double w : *c.wheel_speeds) check.range(w, kAngularSpeedRange_radps, "rad/s", "wheel");
    }
    refuseIf(check);
    grSim_Robot_Command& r = *wire.add_robot_commands();
    r.set_id(static_cast<std::uint32_t>(c.id));
    r.set_kickspeedx(static_cast<float>(c.kick_flat));
    r.set_kickspeedz(static_cast<float>(c.kick_chip));
    r.set_veltangent(static_cast<float>(c.v_R.x()));
    r.set_velnormal(static_cast<float>(c.v_R.y()));
    r.set_velangular(static_cast<float>(c.omega));
    r.set_spinner(c.dribbler);
    r.set_wheelsspeed(c.wheel_speeds.has_value());
    if (c.wheel_speeds) {
      r.set_wheel1(static_cast<float>((*c.wheel_speeds)[0]));
      r.set_wheel2(static_cast<float>((*c.wheel_speeds)[1]));
      r.set_wheel3(static_cast<float>((*c.wheel_speeds)[2]));
      r.set_wheel4(static_cast<float>((*c.wheel_speeds)[3]));
    }
  }
  return packet.SerializeAsString();
}

std::string encodeRobotControl(const std::vector<SimRobotCommand>& commands) {
  RobotControl wire;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    const SimRobotCommand& c = commands[i];
    ItemCheck check(fmt::format("robot_commands[{}]", i));
    check.robotId(c.id < 0 ? std::uint64_t{kMaxRobotId} + 1 : static_cast<std::uint64_t>(c.id));
    RobotCommand& r = *wire.add_robot_commands();
    if (c.move) {
      RobotMoveCommand& m = *r.mutable_move_command();
      if (const auto* local = std::get_if<SimLocalVelocity>(&*c.move)) {
        check.speed(local->forward, local->left, 0.0, "local_velocity forward,left");
        check.range(local->angular, kAngularSpeedRange_radps, "rad/s", "local_velocity angular");
        m.mutable_local_velocity()->set_forward(static_cast<float>(local->forward));
        m.mutable_local_velocity()->set_left(static_cast<float>(local->left));
        m.mutable_local_velocity()->set_angular(static_cast<float>(local->angular));
      } else if (const auto* global = std::get_if<SimGlobalVelocity>(&*c.move)) {
        check.speed(global->v_F.x(), global->v_F.y(), 0.0, "global_velocity vel_x,vel_y");
        check.range(global->angular, kAngularSpeedRange_radps, "rad/s", "global_velocity vel_angular");
        m.mutable_global_velocity()->set_vel_x(static_cast<float>(global->v_F.x()));
        m.mutable_global_velocity()->set_vel_y(static_cast<float>(global->v_F.y()));
        m.mutable_global_velocity()->set_vel_angular(static_cast<float>(global->angular));
      } else {
        const auto& w = std::get<SimWheelVelocity>(*c.move);
        for (double v : {w.front_right, w.back_right, w.back_left, w.front_left}) {
          check.range(v, kVelocityRange_mps, "m/s", "wheel_velocity");
        }
        MoveWheelVelocity& wv = *m.mutable_wheel_velocity();
        wv.set_front_right(static_cast<float>(w.front_right));
        wv.set_back_right(static_cast<float>(w.back_right));
        wv.set_back_left(static_cast<float>(w.back_left));
        wv.set_front_left(static_cast<float>(w.front_left));
      }
    }
    if (c.kick_speed) {
      check.range(*c.kick_speed, kKickSpeedRange_mps, "m/s", "kick_speed");
      r.set_kick_speed(static_cast<float>(*c.kick_speed));
    }
    check.range(c.kick_angle / kDeg, kKickAngleRange_deg, "deg", "kick_angle");
    if (c.kick_angle != 0) r.set_kick_angle(static_cast<float>(c.kick_angle / kDeg));
    if (c.dribbler_speed) {
      check.range(*c.dribbler_speed, kDribblerSpeedRange_radps, "rad/s", "dribbler_speed");
      r.set_dribbler_speed(static_cast<float>(*c.dribbler_speed / kRadpsPerRpm));
    }
    refuseIf(check);
    r.set_id(static_cast<std::uint32_t>(c.id));
  }
  return wire.SerializeAsString();
}

std::string encodeSimulatorCommand(const SimulatorCommandPacket& command) {
  SimulatorCommand wire;
  SimulatorControl& control = *wire.mutable_control();
  if (command.teleport_ball) {
    const SimTeleportBall& b = *command.teleport_ball;
    ItemCheck check("teleport_ball");
    for (const auto& v : {b.x, b.y, b.z}) {
      if (v) check.range(*v, kPositionRange_m, "m", "position");
    }
    check.speed(orZero(b.vx), orZero(b.vy), orZero(b.vz), "vx,vy,vz");
    refuseIf(check);
    TeleportBall& w = *control.mutable_teleport_ball();
    if (b.x) w.set_x(static_cast<float>(*b.x));
    if (b.y) w.set_y(static_cast<float>(*b.y));
    if (b.z) w.set_z(static_cast<float>(*b.z));
    if (b.vx) w.set_vx(static_cast<float>(*b.vx));
    if (b.vy) w.set_vy(static_cast<float>(*b.vy));
    if (b.vz) w.set_vz(static_cast<float>(*b.vz));
    w.set_teleport_safely(b.teleport_safely);
    w.set_roll(b.roll);
    w.set_by_force(b.by_force);
  }
  for (std::size_t i = 0; i < command.teleport_robots.size(); ++i) {
    const SimTeleportRobot& t = command.teleport_robots[i];
    ItemCheck check(fmt::format("teleport_robot[{}]", i));
    check.robotId(t.id < 0 ? std::uint64_t{kMaxRobotId} + 1 : static_cast<std::uint64_t>(t.id));
    for (const auto& v : {t.x, t.y}) {
      if (v) check.range(*v, kPositionRange_m, "m", "position");
    }
    if (t.orientation) check.range(*t.orientation, kAngleRange_rad, "rad", "orientation");
    check.speed(orZero(t.v_x), orZero(t.v_y), 0.0, "v_x,v_y");
    if (t.v_angular) check.range(*t.v_angular, kAngularSpeedRange_radps, "rad/s", "v_angular");
    refuseIf(check);
    TeleportRobot& w = *control.add_teleport_robot();
    w.mutable_id()->set_id(static_cast<std::uint32_t>(t.id));
    w.mutable_id()->set_team(t.team == TeamColor::kYellow ? Team::YELLOW : Team::BLUE);
    if (t.x) w.set_x(static_cast<float>(*t.x));
    if (t.y) w.set_y(static_cast<float>(*t.y));
    if (t.orientation) w.set_orientation(static_cast<float>(*t.orientation));
    if (t.v_x) w.set_v_x(static_cast<float>(*t.v_x));
    if (t.v_y) w.set_v_y(static_cast<float>(*t.v_y));
    if (t.v_angular) w.set_v_angular(static_cast<float>(*t.v_angular));
    if (t.present) w.set_present(*t.present);
    w.set_by_force(t.by_force);
  }
  if (command.simulation_speed) {
    ItemCheck check("simulation_speed");
    check.range(*command.simulation_speed, kSimulationSpeedRange, "", "simulation_speed");
    refuseIf(check);
    control.set_simulation_speed(static_cast<float>(*command.simulation_speed));
  }
  return wire.SerializeAsString();
}

std::optional<std::vector<GrSimRobotStatus>> decodeRobotsStatus(std::string_view payload) {
  Robots_Status wire;
  if (!parseWhole(wire, payload)) return std::nullopt;
  std::vector<GrSimRobotStatus> out;
  for (const Robot_Status& s : wire.robots_status()) {
    if (s.robot_id() < 0 || s.robot_id() > kMaxRobotId) return std::nullopt;
    out.push_back({s.robot_id(), s.infrared(), s.flat_kick(), s.chip_kick()});
  }
  return out;
}

std::optional<SimRobotControlResponse> decodeRobotControlResponse(std::string_view payload) {
  RobotControlResponse wire;
  if (!parseWhole(wire, payload)) return std::nullopt;
  SimRobotControlResponse out;
  out.errors = errorsOf(wire.errors());
  for (const RobotFeedback& f : wire.feedback()) {
    if (f.id().id() > static_cast<std::uint32_t>(kMaxRobotId)) return std::nullopt;
    SimRobotFeedback feedback;
    feedback.team = f.id().team() == Team::YELLOW ? TeamColor::kYellow : TeamColor::kBlue;
    feedback.id = static_cast<int>(f.id().id());
    if (f.has_dribbler_ball_contact()) feedback.dribbler_ball_contact = f.dribbler_ball_contact();
    out.feedback.push_back(feedback);
  }
  return out;
}

std::optional<std::vector<SimulatorErrorInfo>> decodeSimulatorResponse(std::string_view payload) {
  SimulatorResponse wire;
  if (!parseWhole(wire, payload)) return std::nullopt;
  return errorsOf(wire.errors());
}

}  // namespace ssl
