// The simulation loop (sim/simulation.hpp): determinism, the cameras' rate, the ball's height in the
// detections, the referee's goal and kick-off in the messages, the truth against the physics; the
// physics' contact reports (sim/physics.hpp: ballContacts, contactsBegun).
#include "ssltool/sim/simulation.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "ssltool/core/error.hpp"
#include "ssltool/model/chip_model.hpp"
#include "ssltool/params/params.hpp"
#include "ssltool/protocol/league_packets.hpp"

namespace ssl {
namespace {

constexpr double kClockTolerance_s = 1e-9;   // the camera model's capture times are k / rate in double
constexpr double kApexTolerance_m = 1e-3;    // 300 captures a second sample the apex within g·(1/300 s)²/2 = 0.05 mm

struct Recorder final : SimulationSink {
  std::vector<SimMessage> messages;
  std::vector<SimTruth> truths;
  void message(const SimMessage& m) override { messages.push_back(m); }
  void truth(const SimTruth& t) override { truths.push_back(t); }
};

SimulationConfig config(const Params& p, double duration, std::uint64_t seed = 1) {
  SimulationConfig c;
  c.sim = p.sim;
  c.robot = p.robot;
  c.ball = p.ball;
  c.field = p.field;
  c.cameras = simCameraConfig(p.field, seed);
  c.duration = duration;
  return c;
}

TimedCommand command(double t, TeamColor team, int id, Vec2 v_local, double omega = 0) {
  TimedCommand c;
  c.t = t;
  c.robot = {team, id};
  c.command.velocity = v_local;
  c.command.angular_velocity = omega;
  return c;
}

Vec2 frontSpot(const Params& p, const Vec2& robot, double theta, double gap) {
  const double d = p.sim.center_to_dribbler + p.field.ball_radius + gap;
  return robot + d * Vec2(std::cos(theta), std::sin(theta));
}

std::string bytesOf(const Recorder& r) {
  std::string out;
  for (const SimMessage& m : r.messages) out += std::to_string(m.t_receive) + m.payload;
  for (const SimTruth& t : r.truths) {
    out += std::to_string(t.state.t) + std::to_string(t.ball.p_F.x()) + std::to_string(t.ball.p_F.y());
    for (const RobotState& s : t.state.robots) out += std::to_string(s.pos.x()) + std::to_string(s.pos.y());
  }
  return out;
}

}  // namespace

TEST_CASE("the same inputs and seed give the same messages byte for byte; another seed others", "[sim][simulation]") {
  const Params p = Params::defaults();
  const SimPlacement place = kickoffPlacement(p.field, 6);
  std::vector<TimedCommand> cmds = {command(0.2, TeamColor::kBlue, 3, Vec2(1.0, 0)),
                                    command(0.5, TeamColor::kYellow, 3, Vec2(1.0, 0.2), 1.0),
                                    command(1.5, TeamColor::kBlue, 3, Vec2(0, 0))};
  SimulationConfig c = config(p, 2.0);
  c.referee = p.referee;
  Recorder a, b, other;
  runSimulation(c, place, cmds, a);
  runSimulation(c, place, cmds, b);
  c.cameras = simCameraConfig(p.field, 2);
  runSimulation(c, place, cmds, other);
  REQUIRE(!a.messages.empty());
  CHECK(bytesOf(a) == bytesOf(b));
  CHECK(bytesOf(a) != bytesOf(other));
  // Receive order, referee before vision on ties.
  for (std::size_t i = 1; i < a.messages.size(); ++i) CHECK(a.messages[i].t_receive >= a.messages[i - 1].t_receive);
}

TEST_CASE("each camera captures at 75 Hz, and camera 0 sends the geometry with both ball models every 3 s", "[sim][simulation]") {
  const Params p = Params::defaults();
  SimulationConfig c = config(p, 6.5);
  c.cameras.packet_loss = 0;  // every frame arrives
  Recorder r;
  const SimulationSummary s = runSimulation(c, kickoffPlacement(p.field, 2), {}, r);
  std::map<int, std::vector<double>> captures;
  int geometries = 0;
  for (const SimMessage& m : r.messages) {
    REQUIRE(m.type == SimMessage::Type::kVision);
    const std::optional<VisionPacket> packet = decodeVisionPacket(m.payload);
    REQUIRE(packet);
    REQUIRE(packet->detection);
    captures[packet->detection->camera_id].push_back(packet->detection->t_capture);
    if (packet->geometry) {
      ++geometries;
      CHECK(packet->detection->camera_id == 0);
      CHECK(packet->geometry->ball_model);
      REQUIRE(packet->geometry->chip_model);
      CHECK(packet->geometry->chip_model->z == p.sim.damping_z);
      CHECK(packet->geometry->calibrated_camera_ids == std::vector<std::uint32_t>{0, 1, 2, 3});
    }
  }
  CHECK(geometries == 3);  // at 0, 3 and 6 s
  CHECK(s.geometry_packets == 3);
  REQUIRE(captures.size() == 4);
  for (auto& [id, times] : captures) {
    std::sort(times.begin(), times.end());
    // First captures spread over one period (cameraGrid): k / 300 s; then one every 1/75 s up to 6.5 s.
    CHECK(times.front() == Approx(id / 300.0).margin(kClockTolerance_s));
    CHECK(times.size() == static_cast<std::size_t>(std::floor((6.5 - id / 300.0) * 75 + 1e-9)) + 1);
    for (std::size_t i = 1; i < times.size(); ++i) CHECK(times[i] - times[i - 1] == Approx(1 / 75.0).margin(kClockTolerance_s));
  }
}

TEST_CASE("a chipped ball shows its height in the detections, up to the apex of its kick", "[sim][simulation]") {
  const Params p = Params::defaults();
  SimPlacement place;
  place.robots.push_back({TeamColor::kBlue, 0, Vec2(-2, 0), 0});
  place.ball_p_F = frontSpot(p, Vec2(-2, 0), 0, 0.001);
  TimedCommand chip = command(0.1, TeamColor::kBlue, 0, Vec2::Zero());
  const double speed = 4.0;
  chip.command.kick = KickCommand{speed, true, std::nullopt};
  Recorder r;
  runSimulation(config(p, 1.5), place, std::vector<TimedCommand>{chip}, r);
  double max_z = 0;
  for (const SimMessage& m : r.messages) {
    const std::optional<VisionPacket> packet = decodeVisionPacket(m.payload);
    REQUIRE(packet);
    REQUIRE(packet->detection);
    for (const BallDetection& b : packet->detection->balls) max_z = std::max(max_z, b.z);
  }
  // The robot at rest: the ball leaves at 4 m/s at chip_angle; apex (v sin α)² / 2g.
  const double vz = speed * std::sin(p.sim.chip_angle);
  const double apex = chipApexHeight(vz);
  CHECK(apex > 0.1);
  CHECK(max_z == Approx(apex).margin(kApexTolerance_m));
  double max_truth_z = 0;
  for (const SimTruth& t : r.truths) max_truth_z = std::max(max_truth_z, t.ball.z);
  CHECK(max_truth_z == Approx(apex).margin(kApexTolerance_m));
}

TEST_CASE("referee on: a ball kicked into the goal scores, and the messages show the score and the kick-off", "[sim][simulation]") {
  const Params p = Params::defaults();
  SimPlacement place;
  // Yellow defends +x: its robot behind the centre, facing blue's goal at −x.
  place.robots.push_back({TeamColor::kYellow, 0, Vec2(0.3, 0), M_PI});
  place.robots.push_back({TeamColor::kBlue, 1, Vec2(-1, 1), 0});
  // The referee places the ball at the centre at placement_delay (1 s), PREPARE_KICKOFF_YELLOW at
  // stop_duration (4 s), NORMAL_START kickoff_ready_delay later (7 s); the kick at 7.5 s.
  TimedCommand kick = command(7.5, TeamColor::kYellow, 0, Vec2(0.5, 0));
  kick.command.kick = KickCommand{5.0, false, std::nullopt};
  const std::vector<TimedCommand> cmds = {kick, command(8.5, TeamColor::kYellow, 0, Vec2::Zero())};
  SimulationConfig c = config(p, 15);
  c.referee = p.referee;
  Recorder r;
  const SimulationSummary s = runSimulation(c, place, cmds, r);
  CHECK(s.yellow_score == 1);
  CHECK(s.blue_score == 0);
  std::vector<std::string> commands;
  double goal_t = -1;
  for (const SimMessage& m : r.messages) {
    if (m.type != SimMessage::Type::kReferee) continue;
    const std::optional<RefereeMessage> ref = decodeReferee(m.payload);
    REQUIRE(ref);
    if (commands.empty() || commands.back() != ref->info.command) commands.push_back(ref->info.command);
    if (goal_t < 0 && ref->yellow.score == 1) goal_t = m.t_receive;
  }
  CHECK(commands == std::vector<std::string>{"STOP", "PREPARE_KICKOFF_YELLOW", "NORMAL_START", "STOP", "PREPARE_KICKOFF_BLUE"});
  // 5 m/s sliding at 3 m/s² to 3.2 m/s (0.6 s, 2.46 m), then rolling: the 6 m to the goal line in about 1.6 s.
  CHECK(goal_t > 8.5);
  CHECK(goal_t < 10.0);
}

TEST_CASE("the truth at each capture is the physics' state at that time", "[sim][simulation]") {
  const Params p = Params::defaults();
  SimPlacement place;
  place.robots.push_back({TeamColor::kBlue, 2, Vec2(-1, -1), 0.3});
  place.ball_p_F = Vec2(1, 1);
  place.ball_v_F = Vec2(-1.5, 0.5);
  const std::vector<TimedCommand> cmds = {command(0, TeamColor::kBlue, 2, Vec2(1.0, 0.5), 0.8)};
  Recorder r;
  runSimulation(config(p, 1.0), place, cmds, r);
  // The same physics stepped to the same times (no referee, the one command at 0: the captures are
  // the loop's only events) gives the same bits.
  PhysicsWorld world(p.sim, p.robot, p.ball, p.field);
  world.addRobot(TeamColor::kBlue, 2, Vec2(-1, -1), 0.3);
  world.teleportBall(place.ball_p_F, place.ball_v_F);
  world.setCommand(TeamColor::kBlue, 2, cmds[0].command);
  REQUIRE(r.truths.size() > 250);
  for (const SimTruth& t : r.truths) {
    world.step(std::max(0.0, t.state.t - world.time()));
    REQUIRE(t.state.ball);
    CHECK(t.state.ball->pos == world.ball().p_F);
    CHECK(t.state.ball->vel == world.ball().v_F);
    REQUIRE(t.state.robots.size() == 1);
    CHECK(t.state.robots[0].pos == world.robots()[0].p_F);
    CHECK(t.state.robots[0].orientation == world.robots()[0].theta);
  }
}

TEST_CASE("a bad placement or a command for a missing robot names its source", "[sim][simulation]") {
  const Params p = Params::defaults();
  SimPlacement place;
  place.source = "--place f.json: ";
  place.robots.push_back({TeamColor::kBlue, 0, Vec2(0, 0), 0});
  place.robots.push_back({TeamColor::kYellow, 0, Vec2(0.1, 0), 0});  // overlaps the first (radii 0.09 m)
  Recorder r;
  CHECK_THROWS_WITH(runSimulation(config(p, 1), place, {}, r),
                    Catch::StartsWith("--place f.json: robots[1]: "));
  place.robots.pop_back();
  TimedCommand c = command(0.5, TeamColor::kYellow, 4, Vec2::Zero());
  c.source = "--commands c.jsonl: line 7: ";
  CHECK_THROWS_WITH(runSimulation(config(p, 1), place, std::vector<TimedCommand>{c}, r),
                    "--commands c.jsonl: line 7: there is no yellow robot 4 on the field");
}

TEST_CASE("the physics reports who touches the ball and the robot contacts that begin, once", "[sim][physics]") {
  const Params p = Params::defaults();
  PhysicsWorld world(p.sim, p.robot, p.ball, p.field);
  world.addRobot(TeamColor::kBlue, 0, Vec2(-1, 0), 0);
  world.addRobot(TeamColor::kBlue, 6, Vec2(-1, 2), 0);
  world.addRobot(TeamColor::kYellow, 5, Vec2(1, 2), M_PI);
  world.teleportBall(Vec2(-0.5, 0), Vec2(-2, 0));  // rolls into blue 0's front
  RobotCommand c;
  c.frame = RobotCommand::Frame::kGlobal;
  c.velocity = Vec2(-1, 0);
  world.setCommand(TeamColor::kYellow, 5, c);  // drives into blue 6
  bool ball_touched = false;
  int begun = 0;
  for (int i = 0; i < 300; ++i) {
    world.step(0.01);
    for (const RobotRef& r : world.ballContacts()) ball_touched = ball_touched || (r == RobotRef{TeamColor::kBlue, 0});
    for (const RobotContact& k : world.contactsBegun()) {
      if (++begun > 1) continue;  // blue, pushed, brakes and is caught again: only the first impact from rest
      // Yellow at its commanded 1 m/s towards blue, blue at rest.
      const Vec2 v_yellow = k.a.team == TeamColor::kYellow ? k.v_a_F : k.v_b_F;
      const Vec2 v_blue = k.a.team == TeamColor::kYellow ? k.v_b_F : k.v_a_F;
      CHECK(v_yellow.x() == Approx(-1.0).margin(1e-6));
      CHECK(v_blue.norm() < 1e-6);
      CHECK(((k.a == RobotRef{TeamColor::kBlue, 6}) || (k.b == RobotRef{TeamColor::kBlue, 6})));
    }
  }
  CHECK(ball_touched);
  CHECK(begun >= 1);
}

}  // namespace ssl
