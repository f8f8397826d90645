// libFuzzer target: any bytes as each message of the league's simulation protocol
// (lib/protocol/proto/ssl_simulation_*.proto). What a client sends is decoded to SI types as the
// simulator server decodes it (ssl::decodeRobotControl, ssl::decodeSimulatorCommand,
// lib/protocol/simulator_packets.hpp); every message (the synchronous SimulationSyncRequest and the
// simulator's answers SimulatorResponse, RobotControlResponse, SimulationSyncResponse included) is
// also decoded as our receivers decode (ssl::parseWhole) and round-tripped. Invariants: what the
// decoders keep is finite and within core/bounds.hpp's limits (a refused item is left out, with one
// error each), and the answers built from it (RobotControlResponse, SimulatorResponse) parse back.
// Must never crash, leak, hit undefined behaviour or hang.
#include <cstddef>
#include <cstdint>
#include <variant>

#include "fuzz_support.hpp"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"
#include "proto/ssl_simulation_synchronous.pb.h"
#include "ssltool/core/bounds.hpp"
#include "ssltool/protocol/simulator_packets.hpp"

namespace {

using ssl::fuzz::require;

bool validId(int id) { return id >= 0 && id <= ssl::kMaxRobotId; }
bool withinOrAbsent(const std::optional<double>& v, const ssl::Range& range) { return !v || range.contains(*v); }

void checkMove(const ssl::SimMoveCommand& move) {
  if (const auto* l = std::get_if<ssl::SimLocalVelocity>(&move)) {
    require(ssl::isPlausibleSpeed(ssl::Vec2(l->forward, l->left)) && ssl::kAngularSpeedRange_radps.contains(l->angular),
            "a kept local velocity is bounded");
  } else if (const auto* g = std::get_if<ssl::SimGlobalVelocity>(&move)) {
    require(ssl::isPlausibleSpeed(g->v_F) && ssl::kAngularSpeedRange_radps.contains(g->angular),
            "a kept global velocity is bounded");
  } else {
    const auto& w = std::get<ssl::SimWheelVelocity>(move);
    for (const double s : {w.front_right, w.back_right, w.back_left, w.front_left}) {
      require(ssl::kVelocityRange_mps.contains(s), "a kept wheel velocity is bounded");
    }
  }
}

void robotControl(std::string_view bytes) {
  const auto control = ssl::decodeRobotControl(bytes);
  if (!control) return;
  std::vector<ssl::SimRobotFeedback> feedback;
  for (const ssl::SimRobotCommand& c : control->commands) {
    require(validId(c.id), "a kept robot command has an id in 0..kMaxRobotId");
    if (c.move) checkMove(*c.move);
    require(withinOrAbsent(c.kick_speed, ssl::kSpeedRange_mps), "a kept kick speed is in [0, kMaxSpeed_mps]");
    require(c.kick_angle >= 0 && c.kick_angle <= ssl::kMaxKickAngle_rad, "a kept kick angle is in [0, 90 deg]");
    require(withinOrAbsent(c.dribbler_speed, {-ssl::kMaxDribblerSpeed_radps, ssl::kMaxDribblerSpeed_radps}),
            "a kept dribbler speed is bounded");
    feedback.push_back({ssl::TeamColor::kBlue, c.id, c.dribbler_speed.has_value()});
  }
  RobotControlResponse back;
  require(ssl::parseWhole(back, ssl::encodeRobotControlResponse(feedback, control->refused)) &&
              back.feedback_size() == static_cast<int>(feedback.size()) &&
              back.errors_size() == static_cast<int>(control->refused.size()),
          "an encoded RobotControlResponse parses back with every feedback and error");
}

void simulatorCommand(std::string_view bytes) {
  const auto command = ssl::decodeSimulatorCommand(bytes);
  if (!command) return;
  if (const auto& b = command->teleport_ball) {
    require(withinOrAbsent(b->x, ssl::kPositionRange_m) && withinOrAbsent(b->y, ssl::kPositionRange_m) &&
                withinOrAbsent(b->z, ssl::kPositionRange_m),
            "a kept ball teleport's position is bounded");
  }
  for (const ssl::SimTeleportRobot& r : command->teleport_robots) {
    require(validId(r.id), "a kept robot teleport has an id in 0..kMaxRobotId");
    require(withinOrAbsent(r.x, ssl::kPositionRange_m) && withinOrAbsent(r.y, ssl::kPositionRange_m) &&
                withinOrAbsent(r.orientation, ssl::kAngleRange_rad) &&
                withinOrAbsent(r.v_angular, ssl::kAngularSpeedRange_radps) &&
                ssl::isPlausibleSpeed(ssl::Vec2(r.v_x.value_or(0), r.v_y.value_or(0))),
            "a kept robot teleport is bounded");
  }
  require(withinOrAbsent(command->simulation_speed, {0.0, ssl::kMaxSimulationSpeed}),
          "a kept simulation speed is in [0, kMaxSimulationSpeed]");
  SimulatorResponse back;
  require(ssl::parseWhole(back, ssl::encodeSimulatorResponse(command->refused)) &&
              back.errors_size() == static_cast<int>(command->refused.size()),
          "an encoded SimulatorResponse parses back with every error");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = ssl::fuzz::asText(data, size);
  ssl::fuzz::decodeRoundTrip<SimulatorCommand>(bytes);
  ssl::fuzz::decodeRoundTrip<SimulatorResponse>(bytes);
  ssl::fuzz::decodeRoundTrip<RobotControl>(bytes);
  ssl::fuzz::decodeRoundTrip<RobotControlResponse>(bytes);
  ssl::fuzz::decodeRoundTrip<SimulationSyncRequest>(bytes);
  ssl::fuzz::decodeRoundTrip<SimulationSyncResponse>(bytes);
  robotControl(bytes);
  simulatorCommand(bytes);
  return 0;
}
