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

}  // namespace ssl
