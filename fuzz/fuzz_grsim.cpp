// libFuzzer target: any bytes as each grSim packet (lib/protocol/proto/grSim_*.proto): the packet a
// client sends (grSim_Packet: robot commands and replacements), decoded to SI types as the simulator
// server decodes it (ssl::decodeGrSimPacket, lib/protocol/simulator_packets.hpp), and the robot
// status grSim sends back (Robots_Status), whose own parsing is fuzzed; both also round-tripped as
// messages. Invariants: what the decoder keeps is finite and within core/bounds.hpp's limits (a
// refused item is left out), and the status encoder's output parses back. Must never crash, leak,
// hit undefined behaviour or hang.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"
#include "ssltool/core/angles.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/protocol/simulator_packets.hpp"

namespace {

bool validId(int id) { return id >= 0 && id <= ssl::kMaxRobotId; }
bool withinOrAbsent(const std::optional<double>& v, const ssl::Range& range) { return !v || range.contains(*v); }

void checkDecoded(const ssl::GrSimPacket& packet) {
  using ssl::fuzz::require;
  if (packet.commands) {
    for (const ssl::GrSimRobotCommand& c : packet.commands->robots) {
      require(validId(c.id), "a kept grSim command has an id in 0..kMaxRobotId");
      require(ssl::isPlausibleSpeed(c.v_R), "a kept grSim command's velocity is finite and bounded");
      require(ssl::kAngularSpeedRange_radps.contains(c.omega), "a kept grSim command's angular speed is bounded");
      require(ssl::kSpeedRange_mps.contains(c.kick_flat) && ssl::kSpeedRange_mps.contains(c.kick_chip),
              "a kept grSim command's kick speeds are in [0, kMaxSpeed_mps]");
      if (c.wheel_speeds) {
        for (const double w : *c.wheel_speeds) {
          require(ssl::kAngularSpeedRange_radps.contains(w), "a kept grSim command's wheel speeds are bounded");
        }
      }
    }
    require(withinOrAbsent(packet.commands->timestamp, {-ssl::kMaxTimestamp_s, ssl::kMaxTimestamp_s}),
            "a kept grSim timestamp is finite and bounded");
  }
  if (packet.replacement) {
    if (const auto& b = packet.replacement->ball) {
      require(withinOrAbsent(b->x, ssl::kPositionRange_m) && withinOrAbsent(b->y, ssl::kPositionRange_m),
              "a kept ball replacement's position is bounded");
      require(ssl::isPlausibleSpeed(ssl::Vec2(b->vx.value_or(0), b->vy.value_or(0))),
              "a kept ball replacement's velocity is bounded");
    }
    for (const ssl::GrSimRobotReplacement& r : packet.replacement->robots) {
      require(validId(r.id), "a kept robot replacement has an id in 0..kMaxRobotId");
      require(ssl::kPositionRange_m.contains(r.p_F.x()) && ssl::kPositionRange_m.contains(r.p_F.y()),
              "a kept robot replacement's position is bounded");
      require(r.theta_F > -ssl::kPi && r.theta_F <= ssl::kPi, "a kept robot replacement's heading is wrapped");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = ssl::fuzz::asText(data, size);
  ssl::fuzz::decodeRoundTrip<grSim_Packet>(bytes);
  ssl::fuzz::decodeRoundTrip<Robots_Status>(bytes);
  if (const auto packet = ssl::decodeGrSimPacket(bytes)) {
    checkDecoded(*packet);
    // The status of the commanded robots, as a server would answer them: it parses back.
    std::vector<ssl::GrSimRobotStatus> status;
    if (packet->commands) {
      for (const ssl::GrSimRobotCommand& c : packet->commands->robots) status.push_back({c.id, c.dribbler, false, false});
    }
    Robots_Status back;
    ssl::fuzz::require(ssl::parseWhole(back, ssl::encodeRobotsStatus(status)) &&
                back.robots_status_size() == static_cast<int>(status.size()),
            "an encoded Robots_Status parses back with every robot");
  }
  return 0;
}
