#include "ssltool/protocol/simulator_packets.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <variant>

#include <catch2/catch.hpp>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"

namespace ssl {
namespace {

// The wire's floats: a value that a float holds exactly (a dyadic fraction) comes back exactly; the
// others within a float's rounding, 2^-24 relative (6e-8).
constexpr double kFloatRel = 1e-7;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

void fillCommand(grSim_Robot_Command& c, std::uint32_t id) {
  c.set_id(id);
  c.set_kickspeedx(4.5f);
  c.set_kickspeedz(0.0f);
  c.set_veltangent(1.25f);
  c.set_velnormal(-0.5f);
  c.set_velangular(3.0f);
  c.set_spinner(true);
  c.set_wheelsspeed(false);
}

std::string grSimCommandsBytes(const grSim_Packet& packet) { return packet.SerializeAsString(); }

TEST_CASE("a grSim command packet reads as its team, stamp and each robot's local velocity, kicks and dribbler") {
  grSim_Packet packet;
  grSim_Commands& commands = *packet.mutable_commands();
  commands.set_timestamp(12.5);
  commands.set_isteamyellow(true);
  fillCommand(*commands.add_robot_commands(), 7);
  grSim_Robot_Command& chip = *commands.add_robot_commands();
  fillCommand(chip, 3);
  chip.set_kickspeedx(2.0f);
  chip.set_kickspeedz(3.5f);
  chip.set_spinner(false);

  const auto decoded = decodeGrSimPacket(grSimCommandsBytes(packet));
  REQUIRE(decoded);
  CHECK_FALSE(decoded->replacement);
  CHECK(decoded->refused.empty());
  REQUIRE(decoded->commands);
  CHECK(decoded->commands->team == TeamColor::kYellow);
  REQUIRE(decoded->commands->timestamp);
  CHECK(*decoded->commands->timestamp == 12.5);
  REQUIRE(decoded->commands->robots.size() == 2);
  const GrSimRobotCommand& r = decoded->commands->robots[0];
  // grSim's velocities are already m/s and rad/s: the values set above, exactly (dyadic floats).
  CHECK(r.id == 7);
  CHECK(r.v_R.x() == 1.25);
  CHECK(r.v_R.y() == -0.5);
  CHECK(r.omega == 3.0);
  CHECK_FALSE(r.wheel_speeds);
  CHECK(r.kick_flat == 4.5);
  CHECK(r.kick_chip == 0.0);
  CHECK(r.dribbler);
  const GrSimRobotCommand& c = decoded->commands->robots[1];
  CHECK(c.id == 3);
  CHECK(c.kick_flat == 2.0);
  CHECK(c.kick_chip == 3.5);
  CHECK_FALSE(c.dribbler);
}

TEST_CASE("a grSim command with wheelsspeed set carries its four wheel speeds, an absent wheel as 0") {
  grSim_Packet packet;
  grSim_Commands& commands = *packet.mutable_commands();
  commands.set_timestamp(0);
  commands.set_isteamyellow(false);
  grSim_Robot_Command& c = *commands.add_robot_commands();
  fillCommand(c, 0);
  c.set_wheelsspeed(true);
  c.set_wheel1(10.0f);
  c.set_wheel2(-20.5f);
  c.set_wheel4(0.25f);  // wheel3 left out: grSim reads the proto's default 0
  const auto decoded = decodeGrSimPacket(packet.SerializeAsString());
  REQUIRE(decoded);
  REQUIRE(decoded->commands);
  CHECK(decoded->commands->team == TeamColor::kBlue);
  REQUIRE(decoded->commands->robots.size() == 1);
  REQUIRE(decoded->commands->robots[0].wheel_speeds);
  const std::array<double, 4> w = *decoded->commands->robots[0].wheel_speeds;
  CHECK(w[0] == 10.0);
  CHECK(w[1] == -20.5);
  CHECK(w[2] == 0.0);
  CHECK(w[3] == 0.25);
}

TEST_CASE("a grSim replacement reads in metres, the robot's direction from degrees to radians") {
  grSim_Packet packet;
  grSim_Replacement& r = *packet.mutable_replacement();
  grSim_BallReplacement& ball = *r.mutable_ball();
  ball.set_x(1.5);
  ball.set_y(-2.0);
  ball.set_vx(3.0);  // vy left out: the ball keeps its current vy
  grSim_RobotReplacement& robot = *r.add_robots();
  robot.set_x(-4.0);
  robot.set_y(0.75);
  robot.set_dir(90.0);
  robot.set_id(5);
  robot.set_yellowteam(true);
  robot.set_turnon(false);
  grSim_RobotReplacement& turned = *r.add_robots();
  turned.set_x(0);
  turned.set_y(0);
  turned.set_dir(270.0);  // wraps to -90 deg
  turned.set_id(11);
  turned.set_yellowteam(false);

  const auto decoded = decodeGrSimPacket(packet.SerializeAsString());
  REQUIRE(decoded);
  CHECK_FALSE(decoded->commands);
  REQUIRE(decoded->replacement);
  REQUIRE(decoded->replacement->ball);
  const GrSimBallReplacement& b = *decoded->replacement->ball;
  CHECK(b.x == std::optional<double>(1.5));
  CHECK(b.y == std::optional<double>(-2.0));
  CHECK(b.vx == std::optional<double>(3.0));
  CHECK_FALSE(b.vy);
  REQUIRE(decoded->replacement->robots.size() == 2);
  const GrSimRobotReplacement& p = decoded->replacement->robots[0];
  CHECK(p.team == TeamColor::kYellow);
  CHECK(p.id == 5);
  CHECK(p.p_F.x() == -4.0);
  CHECK(p.p_F.y() == 0.75);
  CHECK(p.theta_F == Approx(kPi / 2).margin(1e-15));  // 90° = π/2 rad
  CHECK(p.turn_on == std::optional<bool>(false));
  const GrSimRobotReplacement& q = decoded->replacement->robots[1];
  CHECK(q.team == TeamColor::kBlue);
  CHECK(q.theta_F == Approx(-kPi / 2).margin(1e-15));  // 270° = 3π/2, wrapped into (-π, π]
  CHECK_FALSE(q.turn_on);
}

TEST_CASE("a grSim packet refuses each command and replacement that is out of range, keeping the others") {
  grSim_Packet packet;
  grSim_Commands& commands = *packet.mutable_commands();
  commands.set_timestamp(std::numeric_limits<double>::infinity());  // dropped: the stamp only
  commands.set_isteamyellow(false);
  fillCommand(*commands.add_robot_commands(), 16);  // id above kMaxRobotId 15
  grSim_Robot_Command& nan = *commands.add_robot_commands();
  fillCommand(nan, 1);
  nan.set_veltangent(kNaNf);
  grSim_Robot_Command& fast = *commands.add_robot_commands();
  fillCommand(fast, 2);
  fast.set_veltangent(15.0f);
  fast.set_velnormal(15.0f);  // |v| = 21.2 m/s > kMaxSpeed_mps 20
  grSim_Robot_Command& back = *commands.add_robot_commands();
  fillCommand(back, 4);
  back.set_kickspeedx(-1.0f);  // a kick speed is in [0, 20]
  grSim_Robot_Command& spin = *commands.add_robot_commands();
  fillCommand(spin, 6);
  spin.set_velangular(1001.0f);  // above kMaxAngularSpeed_radps 1000
  grSim_Robot_Command& wheel = *commands.add_robot_commands();
  fillCommand(wheel, 8);
  wheel.set_wheelsspeed(true);
  wheel.set_wheel3(std::numeric_limits<float>::infinity());
  fillCommand(*commands.add_robot_commands(), 9);  // the one good command
  grSim_Replacement& r = *packet.mutable_replacement();
  r.mutable_ball()->set_x(1e6);  // beyond kPositionRange_m (100 m)
  grSim_RobotReplacement& robot = *r.add_robots();
  robot.set_x(0);
  robot.set_y(0);
  robot.set_dir(kNaN);
  robot.set_id(1);
  robot.set_yellowteam(true);

  const auto decoded = decodeGrSimPacket(packet.SerializeAsString());
  REQUIRE(decoded);
  REQUIRE(decoded->commands);
  CHECK_FALSE(decoded->commands->timestamp);
  REQUIRE(decoded->commands->robots.size() == 1);
  CHECK(decoded->commands->robots[0].id == 9);
  REQUIRE(decoded->replacement);
  CHECK_FALSE(decoded->replacement->ball);
  CHECK(decoded->replacement->robots.empty());
  REQUIRE(decoded->refused.size() == 8);  // 6 commands, the ball, the robot
  CHECK(decoded->refused[0] == "robot_commands[0]: id: expected 0..15, got 16");
  CHECK(decoded->refused[1].find("robot_commands[1]: veltangent,velnormal") == 0);
  CHECK(decoded->refused[2] == "robot_commands[2]: veltangent,velnormal: 21.213203435596427 m/s is faster than 20 m/s");
  CHECK(decoded->refused[3].find("robot_commands[3]: kickspeedx: expected at least 0") == 0);
  CHECK(decoded->refused[4].find("robot_commands[4]: velangular: expected at most 1000") == 0);
  CHECK(decoded->refused[5].find("robot_commands[5]: wheel3:") == 0);
  CHECK(decoded->refused[6].find("replacement ball: x: expected at most 100") == 0);
  CHECK(decoded->refused[7].find("replacement robots[0]: dir:") == 0);
}

TEST_CASE("garbage is not a grSim packet, nor one missing a required field") {
  CHECK_FALSE(decodeGrSimPacket(std::string("\xff\xff\xff\xff garbage", 12)));
  grSim_Packet packet;
  packet.mutable_commands()->set_isteamyellow(true);  // timestamp (required) left out
  CHECK_FALSE(decodeGrSimPacket(packet.SerializePartialAsString()));
  CHECK(decodeGrSimPacket(""));  // the empty packet: neither commands nor replacement
}

TEST_CASE("grSim's robot status is encoded as Robots_Status and parses back") {
  const std::string bytes = encodeRobotsStatus({{3, true, false, true}, {15, false, true, false}});
  Robots_Status wire;
  REQUIRE(wire.ParseFromString(bytes));
  REQUIRE(wire.robots_status_size() == 2);
  CHECK(wire.robots_status(0).robot_id() == 3);
  CHECK(wire.robots_status(0).infrared());
  CHECK_FALSE(wire.robots_status(0).flat_kick());
  CHECK(wire.robots_status(0).chip_kick());
  CHECK(wire.robots_status(1).robot_id() == 15);
  CHECK_FALSE(wire.robots_status(1).infrared());
  CHECK(wire.robots_status(1).flat_kick());
  CHECK_FALSE(wire.robots_status(1).chip_kick());
  CHECK_THROWS_AS(encodeRobotsStatus({{16, false, false, false}}), InputError);
  CHECK_THROWS_AS(encodeRobotsStatus({{-1, false, false, false}}), InputError);
}

TEST_CASE("a RobotControl reads each move kind, the kick angle from degrees and the dribbler from rpm") {
  RobotControl wire;
  RobotCommand& local = *wire.add_robot_commands();
  local.set_id(1);
  MoveLocalVelocity& lv = *local.mutable_move_command()->mutable_local_velocity();
  lv.set_forward(1.5f);
  lv.set_left(-0.25f);
  lv.set_angular(2.0f);
  local.set_kick_speed(5.0f);  // kick_angle left out: the proto's default 0, a flat kick
  local.set_dribbler_speed(6000.0f);
  RobotCommand& global = *wire.add_robot_commands();
  global.set_id(2);
  MoveGlobalVelocity& gv = *global.mutable_move_command()->mutable_global_velocity();
  gv.set_vel_x(-3.0f);
  gv.set_vel_y(0.5f);
  gv.set_vel_angular(-1.0f);
  global.set_kick_speed(4.0f);
  global.set_kick_angle(45.0f);
  RobotCommand& wheels = *wire.add_robot_commands();
  wheels.set_id(15);
  MoveWheelVelocity& wv = *wheels.mutable_move_command()->mutable_wheel_velocity();
  wv.set_front_right(1.0f);
  wv.set_back_right(-2.0f);
  wv.set_back_left(3.0f);
  wv.set_front_left(-4.0f);
  RobotCommand& idle = *wire.add_robot_commands();
  idle.set_id(0);  // no move command, no kick, no dribbler

  const auto decoded = decodeRobotControl(wire.SerializeAsString());
  REQUIRE(decoded);
  CHECK(decoded->refused.empty());
  REQUIRE(decoded->commands.size() == 4);

  const SimRobotCommand& a = decoded->commands[0];
  CHECK(a.id == 1);
  REQUIRE(a.move);
  REQUIRE(std::holds_alternative<SimLocalVelocity>(*a.move));
  CHECK(std::get<SimLocalVelocity>(*a.move) == SimLocalVelocity{1.5, -0.25, 2.0});
  CHECK(a.kick_speed == std::optional<double>(5.0));
  CHECK(a.kick_angle == 0.0);
  REQUIRE(a.dribbler_speed);
  CHECK(*a.dribbler_speed == Approx(200.0 * kPi).epsilon(1e-15));  // 6000 rpm = 100 rev/s = 200π rad/s

  const SimRobotCommand& b = decoded->commands[1];
  CHECK(b.id == 2);
  REQUIRE(b.move);
  REQUIRE(std::holds_alternative<SimGlobalVelocity>(*b.move));
  const SimGlobalVelocity& g = std::get<SimGlobalVelocity>(*b.move);
  CHECK(g.v_F.x() == -3.0);
  CHECK(g.v_F.y() == 0.5);
  CHECK(g.angular == -1.0);
  CHECK(b.kick_speed == std::optional<double>(4.0));
  CHECK(b.kick_angle == Approx(kPi / 4).epsilon(1e-15));  // 45° = π/4 rad
  CHECK_FALSE(b.dribbler_speed);

  const SimRobotCommand& c = decoded->commands[2];
  CHECK(c.id == 15);
  REQUIRE(c.move);
  REQUIRE(std::holds_alternative<SimWheelVelocity>(*c.move));
  CHECK(std::get<SimWheelVelocity>(*c.move) == SimWheelVelocity{1.0, -2.0, 3.0, -4.0});

  const SimRobotCommand& d = decoded->commands[3];
  CHECK(d.id == 0);
  CHECK_FALSE(d.move);
  CHECK_FALSE(d.kick_speed);
  CHECK_FALSE(d.dribbler_speed);
}

TEST_CASE("a RobotControl refuses commands that are not finite or out of bounds, with the error code") {
  RobotControl wire;
  auto add = [&](std::uint32_t id) {
    RobotCommand& c = *wire.add_robot_commands();
    c.set_id(id);
    return &c;
  };
  add(99);                                                      // [0] id
  add(1)->mutable_move_command()->mutable_local_velocity()->set_forward(kNaNf);  // [1] NaN (left, angular unset: 0)
  {
    MoveLocalVelocity& v = *add(1)->mutable_move_command()->mutable_local_velocity();  // [2] forward, left, angular set
    v.set_forward(kNaNf);
    v.set_left(0);
    v.set_angular(0);
  }
  {
    MoveGlobalVelocity& v = *add(2)->mutable_move_command()->mutable_global_velocity();  // [3] 25 m/s
    v.set_vel_x(20.0f);
    v.set_vel_y(15.0f);
    v.set_vel_angular(0);
  }
  {
    MoveWheelVelocity& v = *add(3)->mutable_move_command()->mutable_wheel_velocity();  // [4] wheel at -21 m/s
    v.set_front_right(0);
    v.set_back_right(0);
    v.set_back_left(-21.0f);
    v.set_front_left(0);
  }
  add(4)->set_kick_speed(1e30f);                               // [5]
  add(5)->set_kick_angle(91.0f);                               // [6] steeper than straight up
  add(6)->set_kick_angle(-10.0f);                              // [7] into the ground
  add(7)->set_dribbler_speed(std::numeric_limits<float>::infinity());  // [8]
  add(8)->set_dribbler_speed(-6000.0f);                        // accepted: reverse spin, 200π rad/s

  const std::string bytes = wire.SerializePartialAsString();
  // [1] misses left and angular, which MoveLocalVelocity requires: the whole packet is refused.
  CHECK_FALSE(decodeRobotControl(bytes));
  wire.mutable_robot_commands()->DeleteSubrange(1, 1);
  const auto decoded = decodeRobotControl(wire.SerializeAsString());
  REQUIRE(decoded);
  REQUIRE(decoded->commands.size() == 1);
  CHECK(decoded->commands[0].id == 8);
  CHECK(*decoded->commands[0].dribbler_speed == Approx(-200.0 * kPi).epsilon(1e-15));
  REQUIRE(decoded->refused.size() == 8);
  for (const SimulatorErrorInfo& e : decoded->refused) {
    CHECK(e.code == kSimErrorInvalidRobotCommand);
    CHECK_FALSE(e.unsupported_capability);
  }
  CHECK(decoded->refused[0].message == "robot_commands[0]: id: expected 0..15, got 99");
  CHECK(decoded->refused[1].message.find("robot_commands[1]: local_velocity forward,left: expected finite") == 0);
  CHECK(decoded->refused[2].message == "robot_commands[2]: global_velocity vel_x,vel_y: 25 m/s is faster than 20 m/s");
  CHECK(decoded->refused[3].message.find("robot_commands[3]: wheel_velocity back_left: expected at least -20") == 0);
  CHECK(decoded->refused[4].message.find("robot_commands[4]: kick_speed: expected at most 20") == 0);
  CHECK(decoded->refused[5].message.find("robot_commands[5]: kick_angle: expected at most 90 deg") == 0);
  CHECK(decoded->refused[6].message.find("robot_commands[6]: kick_angle: expected at least 0 deg") == 0);
  CHECK(decoded->refused[7].message.find("robot_commands[7]: dribbler_speed") == 0);
}

TEST_CASE("a RobotControl's bounds are inclusive: a kick straight up at 20 m/s is kept") {
  RobotControl wire;
  RobotCommand& c = *wire.add_robot_commands();
  c.set_id(15);
  c.set_kick_speed(20.0f);   // kMaxSpeed_mps
  c.set_kick_angle(90.0f);   // the steepest: π/2 rad, kMaxKickAngle_rad
  const auto decoded = decodeRobotControl(wire.SerializeAsString());
  REQUIRE(decoded);
  CHECK(decoded->refused.empty());
  REQUIRE(decoded->commands.size() == 1);
  CHECK(decoded->commands[0].kick_speed == std::optional<double>(20.0));
  CHECK(decoded->commands[0].kick_angle == Approx(kMaxKickAngle_rad).epsilon(1e-15));
  CHECK(decoded->commands[0].kick_angle <= kMaxKickAngle_rad);
}

TEST_CASE("garbage is not a RobotControl") {
  CHECK_FALSE(decodeRobotControl(std::string("\x0a\x05\x08", 3)));  // a truncated sub-message
  RobotControl missing;
  missing.add_robot_commands();  // id (required) left out
  CHECK_FALSE(decodeRobotControl(missing.SerializePartialAsString()));
}

TEST_CASE("a RobotControlResponse carries each robot's feedback and the errors, and parses back") {
  const std::vector<SimulatorErrorInfo> errors = {
      {std::string(kSimErrorInvalidRobotCommand), "robot_commands[0]: id: expected 0..15, got 99", std::nullopt},
      {std::string(kSimErrorUnsupportedVelocity), "no wheels", SimulatorCapability::kMoveWheelVelocity}};
  const std::string bytes = encodeRobotControlResponse(
      {{TeamColor::kYellow, 4, true}, {TeamColor::kBlue, 0, std::nullopt}}, errors);
  RobotControlResponse wire;
  REQUIRE(wire.ParseFromString(bytes));
  REQUIRE(wire.feedback_size() == 2);
  CHECK(wire.feedback(0).id().id() == 4);
  CHECK(wire.feedback(0).id().team() == Team::YELLOW);
  CHECK(wire.feedback(0).has_dribbler_ball_contact());
  CHECK(wire.feedback(0).dribbler_ball_contact());
  CHECK(wire.feedback(1).id().id() == 0);
  CHECK(wire.feedback(1).id().team() == Team::BLUE);
  CHECK_FALSE(wire.feedback(1).has_dribbler_ball_contact());
  REQUIRE(wire.errors_size() == 2);
  CHECK(wire.errors(0).code() == "INVALID_ROBOT_COMMAND");
  CHECK(wire.errors(0).message() == errors[0].message);
  CHECK_FALSE(wire.errors(0).has_unsupported_capability());
  CHECK(wire.errors(1).code() == "UNSUPPORTED_VELOCITY");
  CHECK(wire.errors(1).unsupported_capability() == SIMULATOR_CAPABILITY_MOVE_WHEEL_VELOCITY);  // = 2 on the wire
  CHECK_THROWS_AS(encodeRobotControlResponse({{TeamColor::kBlue, 16, std::nullopt}}), InputError);
}

TEST_CASE("a SimulatorCommand reads the teleports in metres and radians, and the simulation speed") {
  SimulatorCommand wire;
  SimulatorControl& c = *wire.mutable_control();
  TeleportBall& ball = *c.mutable_teleport_ball();
  ball.set_x(1.0f);
  ball.set_y(-0.5f);
  ball.set_z(0.25f);
  ball.set_vx(2.0f);
  ball.set_vy(0.0f);  // vz left out
  ball.set_teleport_safely(true);
  ball.set_roll(true);
  TeleportRobot& robot = *c.add_teleport_robot();
  robot.mutable_id()->set_id(9);
  robot.mutable_id()->set_team(Team::YELLOW);
  robot.set_x(-3.0f);
  robot.set_y(2.5f);
  robot.set_orientation(0.1f);  // [rad] on the wire: kept as rad (0.1 is not a dyadic float)
  robot.set_v_x(0.5f);
  robot.set_v_angular(-2.0f);
  robot.set_present(true);
  robot.set_by_force(true);
  TeleportRobot& removed = *c.add_teleport_robot();
  removed.mutable_id()->set_id(0);
  removed.mutable_id()->set_team(Team::BLUE);
  removed.set_present(false);
  c.set_simulation_speed(2.5f);

  const auto decoded = decodeSimulatorCommand(wire.SerializeAsString());
  REQUIRE(decoded);
  CHECK(decoded->refused.empty());
  CHECK_FALSE(decoded->has_config);
  REQUIRE(decoded->teleport_ball);
  const SimTeleportBall& b = *decoded->teleport_ball;
  CHECK(b.x == std::optional<double>(1.0));
  CHECK(b.y == std::optional<double>(-0.5));
  CHECK(b.z == std::optional<double>(0.25));
  CHECK(b.vx == std::optional<double>(2.0));
  CHECK(b.vy == std::optional<double>(0.0));
  CHECK_FALSE(b.vz);
  CHECK(b.teleport_safely);
  CHECK(b.roll);
  CHECK_FALSE(b.by_force);
  REQUIRE(decoded->teleport_robots.size() == 2);
  const SimTeleportRobot& r = decoded->teleport_robots[0];
  CHECK(r.team == TeamColor::kYellow);
  CHECK(r.id == 9);
  CHECK(r.x == std::optional<double>(-3.0));
  CHECK(r.y == std::optional<double>(2.5));
  REQUIRE(r.orientation);
  CHECK(*r.orientation == Approx(0.1).epsilon(kFloatRel));
  CHECK(r.v_x == std::optional<double>(0.5));
  CHECK_FALSE(r.v_y);
  CHECK(r.v_angular == std::optional<double>(-2.0));
  CHECK(r.present == std::optional<bool>(true));
  CHECK(r.by_force);
  const SimTeleportRobot& gone = decoded->teleport_robots[1];
  CHECK(gone.team == TeamColor::kBlue);
  CHECK(gone.id == 0);
  CHECK_FALSE(gone.x);
  CHECK_FALSE(gone.orientation);
  CHECK(gone.present == std::optional<bool>(false));
  CHECK_FALSE(gone.by_force);
  CHECK(decoded->simulation_speed == std::optional<double>(2.5));
}

TEST_CASE("a SimulatorCommand refuses teleports and a speed that are not finite or out of bounds") {
  SimulatorCommand wire;
  wire.mutable_config();  // an empty SimulatorConfig: noted, not decoded
  SimulatorControl& c = *wire.mutable_control();
  c.mutable_teleport_ball()->set_vz(kNaNf);
  TeleportRobot& no_team = *c.add_teleport_robot();
  no_team.mutable_id()->set_id(1);
  TeleportRobot& unknown_team = *c.add_teleport_robot();
  unknown_team.mutable_id()->set_id(1);
  unknown_team.mutable_id()->set_team(Team::UNKNOWN);
  TeleportRobot& no_id = *c.add_teleport_robot();
  no_id.mutable_id()->set_team(Team::BLUE);
  TeleportRobot& far = *c.add_teleport_robot();
  far.mutable_id()->set_id(2);
  far.mutable_id()->set_team(Team::BLUE);
  far.set_y(-150.0f);  // beyond kPositionRange_m
  TeleportRobot& spinning = *c.add_teleport_robot();
  spinning.mutable_id()->set_id(3);
  spinning.mutable_id()->set_team(Team::YELLOW);
  spinning.set_v_angular(-2000.0f);
  TeleportRobot& fine = *c.add_teleport_robot();
  fine.mutable_id()->set_id(4);
  fine.mutable_id()->set_team(Team::YELLOW);
  c.set_simulation_speed(-1.0f);

  const auto decoded = decodeSimulatorCommand(wire.SerializeAsString());
  REQUIRE(decoded);
  CHECK(decoded->has_config);
  CHECK_FALSE(decoded->teleport_ball);
  CHECK_FALSE(decoded->simulation_speed);
  REQUIRE(decoded->teleport_robots.size() == 1);
  CHECK(decoded->teleport_robots[0].id == 4);
  REQUIRE(decoded->refused.size() == 7);
  CHECK(decoded->refused[0].code == kSimErrorInvalidTeleport);
  CHECK(decoded->refused[0].message.find("teleport_ball: vx,vy,vz: expected finite") == 0);
  CHECK(decoded->refused[1].message == "teleport_robot[0]: team: expected YELLOW or BLUE");
  CHECK(decoded->refused[2].message == "teleport_robot[1]: team: expected YELLOW or BLUE");
  CHECK(decoded->refused[3].message == "teleport_robot[2]: id: missing");
  CHECK(decoded->refused[4].message.find("teleport_robot[3]: y: expected at least -100 m") == 0);
  CHECK(decoded->refused[5].message.find("teleport_robot[4]: v_angular: expected at least -1000 rad/s") == 0);
  for (int i = 1; i <= 5; ++i) CHECK(decoded->refused[static_cast<std::size_t>(i)].code == kSimErrorInvalidTeleport);
  CHECK(decoded->refused[6].code == kSimErrorInvalidSimulationSpeed);
  CHECK(decoded->refused[6].message.find("simulation_speed: factor: expected at least 0") == 0);

  SimulatorCommand too_fast;
  too_fast.mutable_control()->set_simulation_speed(1e5f);  // above kMaxSimulationSpeed 1e4
  const auto fast = decodeSimulatorCommand(too_fast.SerializeAsString());
  REQUIRE(fast);
  CHECK_FALSE(fast->simulation_speed);
  REQUIRE(fast->refused.size() == 1);
  CHECK(fast->refused[0].code == kSimErrorInvalidSimulationSpeed);
}

TEST_CASE("garbage is not a SimulatorCommand, nor one whose TeleportRobot lacks its id") {
  CHECK_FALSE(decodeSimulatorCommand(std::string("\x0a\xff", 2)));
  SimulatorCommand missing;
  missing.mutable_control()->add_teleport_robot();  // id (required) left out
  CHECK_FALSE(decodeSimulatorCommand(missing.SerializePartialAsString()));
  const auto empty = decodeSimulatorCommand("");
  REQUIRE(empty);
  CHECK_FALSE(empty->teleport_ball);
  CHECK(empty->teleport_robots.empty());
  CHECK_FALSE(empty->simulation_speed);
  CHECK_FALSE(empty->has_config);
}

TEST_CASE("a SimulatorResponse carries the errors and parses back") {
  const std::string bytes = encodeSimulatorResponse(
      {{std::string(kSimErrorUnsupportedConfig), "robot specs are not supported", std::nullopt},
       {"X", "", SimulatorCapability::kUnknown},
       {"Y", "", SimulatorCapability::kMoveLocalVelocity},
       {"Z", "", SimulatorCapability::kMoveGlobalVelocity}});
  SimulatorResponse wire;
  REQUIRE(wire.ParseFromString(bytes));
  REQUIRE(wire.errors_size() == 4);
  CHECK(wire.errors(0).code() == "UNSUPPORTED_CONFIG");
  CHECK(wire.errors(0).message() == "robot specs are not supported");
  CHECK_FALSE(wire.errors(0).has_unsupported_capability());
  // The league's numbers (ssl_simulation_error.proto): UNKNOWN 1, LOCAL 3, GLOBAL 4.
  CHECK(static_cast<int>(wire.errors(1).unsupported_capability()) == 1);
  CHECK(static_cast<int>(wire.errors(2).unsupported_capability()) == 3);
  CHECK(static_cast<int>(wire.errors(3).unsupported_capability()) == 4);
  CHECK(encodeSimulatorResponse({}).empty());  // no errors: the empty message
}

}  // namespace
}  // namespace ssl

// The client's side: what the encoders write, the server's decoders read back as it was (values a
// float holds exactly), and what the server answers, the client's decoders read.
namespace ssl {
namespace {

TEST_CASE("grSim commands and robot control round-trip through the client's encoders and the server's decoders") {
  GrSimCommands g;
  g.team = TeamColor::kYellow;
  g.timestamp = 2.5;
  g.robots.push_back({3, Vec2(1.25, -0.5), 2.0, std::nullopt, 4.5, 0.0, true});
  g.robots.push_back({7, Vec2::Zero(), 0.0, std::array<double, 4>{1, -2, 3.5, -4}, 0.0, 2.0, false});
  const std::optional<GrSimPacket> back = decodeGrSimPacket(encodeGrSimCommands(g));
  REQUIRE(back);
  REQUIRE(back->commands);
  CHECK(back->commands->team == TeamColor::kYellow);
  CHECK(back->commands->timestamp == 2.5);
  REQUIRE(back->commands->robots.size() == 2);
  CHECK(back->commands->robots[0] == g.robots[0]);
  CHECK(back->commands->robots[1] == g.robots[1]);
  CHECK(back->refused.empty());

  std::vector<SimRobotCommand> rc(3);
  rc[0].id = 0;
  rc[0].move = SimLocalVelocity{1.5, 0.25, -1.0};
  rc[0].kick_speed = 4.0;
  rc[1].id = 1;
  rc[1].move = SimGlobalVelocity{Vec2(-0.5, 0.75), 0.5};
  rc[1].dribbler_speed = 60 * 2 * kPi / 60;  // 60 rpm
  rc[2].id = 15;
  rc[2].move = SimWheelVelocity{0.5, -0.5, 0.25, -0.25};
  rc[2].kick_speed = 3.0;
  rc[2].kick_angle = 45 * kDeg;
  const std::optional<SimRobotControl> control = decodeRobotControl(encodeRobotControl(rc));
  REQUIRE(control);
  REQUIRE(control->commands.size() == 3);
  CHECK(control->refused.empty());
  CHECK(control->commands[0] == rc[0]);
  CHECK(std::get<SimGlobalVelocity>(*control->commands[1].move) == std::get<SimGlobalVelocity>(*rc[1].move));
  CHECK(*control->commands[1].dribbler_speed == Approx(*rc[1].dribbler_speed).epsilon(kFloatRel));
  CHECK(std::get<SimWheelVelocity>(*control->commands[2].move) == std::get<SimWheelVelocity>(*rc[2].move));
  CHECK(control->commands[2].kick_angle == Approx(45 * kDeg).epsilon(kFloatRel));
}

TEST_CASE("the client's encoders refuse what no simulator would take, naming the item") {
  GrSimCommands g;
  g.robots.push_back({16, Vec2::Zero(), 0, std::nullopt, 0, 0, false});
  CHECK_THROWS_WITH(encodeGrSimCommands(g), Catch::Contains("robot_commands[0]: id"));
  g.robots[0].id = 1;
  g.robots[0].omega = kNaN;
  CHECK_THROWS_WITH(encodeGrSimCommands(g), Catch::Contains("velangular"));
  std::vector<SimRobotCommand> rc(1);
  rc[0].kick_speed = -1;
  CHECK_THROWS_WITH(encodeRobotControl(rc), Catch::Contains("kick_speed"));
  SimulatorCommandPacket c;
  c.simulation_speed = 1e9;
  CHECK_THROWS_AS(encodeSimulatorCommand(c), InputError);
}

TEST_CASE("a teleport and a speed round-trip; the server's answers read back on the client's side") {
  SimulatorCommandPacket c;
  SimTeleportBall b;
  b.x = 0.5;
  b.y = -1.25;
  b.vx = 1.0;
  b.teleport_safely = true;
  c.teleport_ball = b;
  SimTeleportRobot t;
  t.team = TeamColor::kYellow;
  t.id = 4;
  t.x = 2.0;
  t.y = 1.0;
  t.orientation = 0.5;
  t.present = true;
  c.teleport_robots.push_back(t);
  c.simulation_speed = 2.0;
  const std::optional<SimulatorCommandPacket> back = decodeSimulatorCommand(encodeSimulatorCommand(c));
  REQUIRE(back);
  CHECK(*back->teleport_ball == b);
  REQUIRE(back->teleport_robots.size() == 1);
  CHECK(back->teleport_robots[0] == t);
  CHECK(back->simulation_speed == 2.0);

  const std::vector<GrSimRobotStatus> status{{0, true, false, true}, {5, false, true, false}};
  CHECK(decodeRobotsStatus(encodeRobotsStatus(status)) == status);
  const std::vector<SimRobotFeedback> feedback{{TeamColor::kBlue, 2, true}, {TeamColor::kBlue, 3, std::nullopt}};
  const std::vector<SimulatorErrorInfo> errors{
      {std::string(kSimErrorUnsupportedVelocity), "no wheels here", SimulatorCapability::kMoveWheelVelocity}};
  const std::optional<SimRobotControlResponse> response =
      decodeRobotControlResponse(encodeRobotControlResponse(feedback, errors));
  REQUIRE(response);
  CHECK(response->feedback == feedback);
  CHECK(response->errors == errors);
  CHECK(decodeSimulatorResponse(encodeSimulatorResponse(errors)) == errors);
  CHECK_FALSE(decodeRobotsStatus("\xff\xff"));
  CHECK_FALSE(decodeRobotControlResponse("\xff\xff"));
}

}  // namespace
}  // namespace ssl
