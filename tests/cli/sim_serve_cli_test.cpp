// `ssltool sim --serve` end to end on loopback (issue #17, point 5): one robot driven by grSim
// packets, one by the simulation protocol, both read back from the vision it sends; the grSim
// status, the RobotControlResponse and the SimulatorResponse that come back; a teleport; a
// malformed packet noted and counted; SIGINT ends it with exit 0 and its log written. And the
// usage errors of the serving options.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"
#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/net/udp.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
using namespace std::chrono_literals;
using nlohmann::json;

void writeTextFile(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// 8 ports on loopback for this process, below Linux's ephemeral range (32768 on) so that no
/// client socket holds one, and apart from the other tests' (40000 on), so that parallel runs do
/// not meet.
int testPortBase() { return 21000 + static_cast<int>(::getpid() % 1400) * 8; }

// Where each robot is seen last in the vision received, and when the ball was.
struct Seen {
  std::map<std::pair<int, int>, Vec2> robots;  // (team: 0 yellow, 1 blue, id) → the last detection
  std::optional<Vec2> ball;
  int frames = 0;
};

void readVision(UdpReceiver& vision, Seen& seen, std::chrono::milliseconds for_how_long) {
  const auto until = std::chrono::steady_clock::now() + for_how_long;
  while (std::chrono::steady_clock::now() < until) {
    const std::optional<Datagram> d = vision.receive(10ms);
    if (!d) continue;
    const std::optional<VisionPacket> p = decodeVisionPacket(d->payload);
    REQUIRE(p);
    if (!p->detection) continue;
    ++seen.frames;
    for (const RobotDetection& r : p->detection->robots) {
      seen.robots[{r.team == TeamColor::kBlue ? 1 : 0, r.id}] = r.pos;
    }
    if (!p->detection->balls.empty()) seen.ball = p->detection->balls.front().pos;
  }
}

std::string grSimForward(double forward_mps) {
  grSim_Packet packet;
  grSim_Commands* commands = packet.mutable_commands();
  commands->set_timestamp(0);
  commands->set_isteamyellow(false);
  grSim_Robot_Command* c = commands->add_robot_commands();
  c->set_id(0);
  c->set_kickspeedx(0);
  c->set_kickspeedz(0);
  c->set_veltangent(static_cast<float>(forward_mps));
  c->set_velnormal(0);
  c->set_velangular(0);
  c->set_spinner(false);
  c->set_wheelsspeed(false);
  return packet.SerializeAsString();
}

std::string simGlobal(double vx, double vy) {
  RobotControl control;
  RobotCommand* c = control.add_robot_commands();
  c->set_id(0);
  MoveGlobalVelocity* v = c->mutable_move_command()->mutable_global_velocity();
  v->set_vel_x(static_cast<float>(vx));
  v->set_vel_y(static_cast<float>(vy));
  v->set_vel_angular(0);
  return control.SerializeAsString();
}

TEST_CASE("sim --serve: a robot driven by grSim and one by the simulation protocol move as told, seen in vision",
          "[cli][sim][serve]") {
  const TempDir tmp("sim_serve");
  const std::string dir = tmp.string();
  writeTextFile(dir + "/place.json", R"({"ball": {"pos": [0, -2]},
    "robots": [{"team": "blue", "id": 0, "pos": [-1, 0], "orientation": 0},
               {"team": "yellow", "id": 0, "pos": [1, 1], "orientation": 0}]})");
  // A command timeout of 0.3 s: longer than any gap a loaded machine puts between our packets.
  writeTextFile(dir + "/params.json", R"({"sim": {"command_timeout": 0.3}})");
  const int base = testPortBase();
  auto port = [&](int k) { return std::to_string(base + k); };
  UdpReceiver vision(parseEndpoint("127.0.0.1:" + port(0)));
  UdpReceiver blue_status(parseEndpoint("127.0.0.1:" + port(5)));
  BackgroundSsltool server({"sim", "--serve", "--place", dir + "/place.json", "--params", dir + "/params.json",
                            "--vision", "127.0.0.1:" + port(0), "--grsim-port", "127.0.0.1:" + port(1),
                            "--control-port", "127.0.0.1:" + port(2), "--blue-port", "127.0.0.1:" + port(3),
                            "--yellow-port", "127.0.0.1:" + port(4), "--status-ports", port(5) + "," + port(6),
                            "--log", dir + "/served.log", "--json"});
  // The server is up once vision arrives.
  Seen seen;
  for (int i = 0; i < 300 && seen.frames == 0; ++i) readVision(vision, seen, 50ms);
  REQUIRE(seen.frames > 0);
  readVision(vision, seen, 100ms);
  REQUIRE(seen.robots.count({1, 0}) == 1);
  REQUIRE(seen.robots.count({0, 0}) == 1);
  const Vec2 blue_start = seen.robots[{1, 0}];
  const Vec2 yellow_start = seen.robots[{0, 0}];
  CHECK((blue_start - Vec2(-1, 0)).norm() < 0.02);  // the camera model's noise is millimetres
  CHECK((yellow_start - Vec2(1, 1)).norm() < 0.02);

  UdpSender to_grsim(parseEndpoint("127.0.0.1:" + port(1)));
  UdpSender to_yellow(parseEndpoint("127.0.0.1:" + port(4)));
  UdpSender to_control(parseEndpoint("127.0.0.1:" + port(2)));
  to_grsim.send("not a grSim packet");

  // 1 s of commands every 20 ms: blue forward (+x, its heading) at 1 m/s over grSim, yellow at
  // (0, −0.8) m/s in the field frame over the simulation protocol; then both told to stop.
  int responses = 0;
  bool ball_contact_field = false;
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < 50; ++i) {
    to_grsim.send(grSimForward(1.0));
    to_yellow.send(simGlobal(0, -0.8));
    while (const std::optional<Datagram> r = to_yellow.receiveReply(0ms)) {
      RobotControlResponse response;
      REQUIRE(response.ParseFromString(r->payload));
      CHECK(response.errors_size() == 0);
      REQUIRE(response.feedback_size() == 1);  // yellow's one robot
      CHECK(response.feedback(0).id().id() == 0);
      ball_contact_field = response.feedback(0).has_dribbler_ball_contact();
      ++responses;
    }
    readVision(vision, seen, std::chrono::duration_cast<std::chrono::milliseconds>(started + (i + 1) * 20ms -
                                                                                    std::chrono::steady_clock::now()));
  }
  to_grsim.send(grSimForward(0));
  to_yellow.send(simGlobal(0, 0));
  const double driven_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  readVision(vision, seen, 1000ms);  // both brake to rest (at most 1 m/s / 6 m/s² ≈ 0.17 s)
  CHECK(responses >= 40);
  CHECK(ball_contact_field);

  // Each moved as told for the time it was driven, T: at v with the ramps of the drive, up at
  // robot.a_max 3.5 m/s² (v²/(2a) lost) and down at sim.brake_acceleration 6 m/s² (v²/(2b) won):
  // blue T − 0.060 m along +x, yellow 0.8 T − 0.038 m along −y; neither sideways. The margin is
  // the commands' timing on a loaded machine (a packet 20 ms late moves 2 cm).
  const Vec2 blue_moved = seen.robots[{1, 0}] - blue_start;
  const Vec2 yellow_moved = seen.robots[{0, 0}] - yellow_start;
  CHECK(blue_moved.x() == Approx(driven_s - 1.0 / 7 + 1.0 / 12).margin(0.06));
  CHECK(std::abs(blue_moved.y()) < 0.03);
  CHECK(yellow_moved.y() == Approx(-(0.8 * driven_s - 0.64 / 7 + 0.64 / 12)).margin(0.06));
  CHECK(std::abs(yellow_moved.x()) < 0.03);

  // One command, then silence: the robot stops once the timeout (0.3 s) passes. Up to 0.5 m/s in
  // 0.143 s (0.036 m), 0.157 s at it (0.078 m), braking (0.021 m): 0.135 m, not the 0.5 m a second.
  to_yellow.send(simGlobal(0.5, 0));
  readVision(vision, seen, 1000ms);
  const double timed_out_x = seen.robots[{0, 0}].x() - (yellow_start + yellow_moved).x();
  CHECK(timed_out_x == Approx(0.135).margin(0.04));

  // grSim's status came back to the command sender's address on the blue status port.
  int statuses = 0;
  while (const std::optional<Datagram> d = blue_status.receive(0ms)) {
    Robots_Status status;
    REQUIRE(status.ParseFromString(d->payload));
    REQUIRE(status.robots_status_size() == 1);
    CHECK(status.robots_status(0).robot_id() == 0);
    CHECK_FALSE(status.robots_status(0).flat_kick());
    ++statuses;
  }
  CHECK(statuses >= 40);

  // A teleport of the ball over the simulation protocol's control port, answered without errors.
  SimulatorCommand command;
  TeleportBall* ball = command.mutable_control()->mutable_teleport_ball();
  ball->set_x(0.5f);
  ball->set_y(0.5f);
  ball->set_vx(0);
  ball->set_vy(0);
  to_control.send(command.SerializeAsString());
  const std::optional<Datagram> reply = to_control.receiveReply(2000ms);
  REQUIRE(reply);
  SimulatorResponse response;
  REQUIRE(response.ParseFromString(reply->payload));
  CHECK(response.errors_size() == 0);
  seen.ball.reset();
  readVision(vision, seen, 300ms);
  REQUIRE(seen.ball);
  CHECK((*seen.ball - Vec2(0.5, 0.5)).norm() < 0.02);

  server.signal(SIGINT);
  REQUIRE(server.wait(10s) == 0);
  const json summary = json::parse(server.out());
  CHECK(summary["served"]["grsim_packets"] == 51);
  CHECK(summary["served"]["robot_control_packets"] == 52);
  CHECK(summary["served"]["control_packets"] == 1);
  CHECK(summary["served"]["malformed_packets"] == 1);
  CHECK(summary["served"]["refused_items"] == 0);
  CHECK(summary["commands"] == 103);
  CHECK(summary["served"]["expired_commands"] == 1);
  CHECK(server.err().find("not a grSim_Packet") != std::string::npos);
  // The log holds what was served: vision all along.
  LogReader log(dir + "/served.log");
  LogMessage m;
  int logged = 0;
  while (log.next(m)) ++logged;
  CHECK(logged == summary["vision_messages"].get<int>());
  CHECK(logged > 100);
}

TEST_CASE("sim --serve: the serving options are refused without it, bad ports with exit 2", "[cli][sim][serve]") {
  struct Case {
    std::string args, expected;
  };
  for (const Case& c : {Case{"sim --vision 127.0.0.1:10020", "--vision: only with --serve"},
                        Case{"sim --speed 2", "--speed: only with --serve"},
                        Case{"sim --referee 224.5.23.1:10003", "an address only with --serve"},
                        Case{"sim --serve --status-ports 30011", "--status-ports: expected two ports"},
                        Case{"sim --serve --grsim-port 70000", "--grsim-port"},
                        Case{"sim --serve --speed 0", "--speed: expected a factor"},
                        Case{"sim --serve --commands x.jsonl", "--commands: not with --serve"},
                        Case{"sim --serve --realtime --speed 2", "--speed"}}) {
    INFO(c.args);
    const RunResult r = runSsltool(c.args);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(c.expected) != std::string::npos);
  }
}

TEST_CASE("sim --serve --duration ends by itself; a port in use is a failure, exit 1", "[cli][sim][serve]") {
  const int base = testPortBase();
  auto port = [&](int k) { return std::to_string(base + k); };
  const std::string ports = " --grsim-port 127.0.0.1:" + port(1) + " --control-port 127.0.0.1:" + port(2) +
                            " --blue-port 127.0.0.1:" + port(3) + " --yellow-port 127.0.0.1:" + port(4) +
                            " --vision 127.0.0.1:" + port(0);
  // With the built-in referee sending to a unicast port of ours: 2 s at 10× in 0.2 s of wall
  // clock, a Referee message every 0.1 s of simulated time (t = 0, 0.1, ..., 2.0: 21).
  UdpReceiver referee(parseEndpoint("127.0.0.1:" + port(7)));
  const RunResult r = runSsltool("sim --serve --speed 10 --duration 2 --json --referee 127.0.0.1:" + port(7) + ports);
  REQUIRE(r.exit_code == 0);
  const json summary = json::parse(r.out);
  CHECK(summary["duration"] == Approx(2.0));
  CHECK(summary["referee_messages"] == 21);
  int referee_messages = 0;
  while (const std::optional<Datagram> d = referee.receive(0ms)) {
    const std::optional<RefereeMessage> m = decodeReferee(d->payload);
    REQUIRE(m);
    ++referee_messages;
  }
  CHECK(referee_messages == 21);
  const UdpReceiver taken(parseEndpoint("127.0.0.1:" + port(3)));
  const RunResult busy = runSsltool("sim --serve --duration 1" + ports);
  CHECK(busy.exit_code == 1);
  CHECK(busy.err.find(port(3)) != std::string::npos);
}

}  // namespace
}  // namespace ssl::test
