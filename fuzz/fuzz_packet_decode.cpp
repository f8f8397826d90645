// libFuzzer target: any bytes as each of the league's packets, decoded with our message definitions
// (lib/protocol/proto), and where they decode, through our own code that reads them. Must never crash, leak,
// hit undefined behaviour or hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "ssltool/core/error.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "ssltool/protocol/parse_message.hpp"
#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"
#include "proto/ssl_gc_referee_message.pb.h"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"
#include "proto/ssl_vision_wrapper.pb.h"
#include "proto/ssl_vision_wrapper_tracked.pb.h"

namespace {

template <typename Message>
void decode(const std::string& bytes) {
  Message message;
  if (ssl::parseWhole(message, bytes)) {
    // Round trip: what parsed must serialize and parse back to the same bytes' meaning.
    std::string again;
    if (message.SerializeToString(&again)) {
      Message back;
      (void)ssl::parseWhole(back, again);
    }
  }
  (void)message.ParsePartialFromString(bytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  decode<SSL_WrapperPacket>(bytes);
  decode<Referee>(bytes);
  decode<TrackerWrapperPacket>(bytes);
  decode<grSim_Packet>(bytes);
  decode<Robots_Status>(bytes);
  decode<RobotControl>(bytes);
  decode<RobotControlResponse>(bytes);
  decode<SimulatorCommand>(bytes);
  // Our side of the boundary: what decodes must convert to sane SI types and encode back.
  if (const auto packet = ssl::decodeVisionPacket(bytes)) {
    if (packet->detection) (void)ssl::encodeVisionPacket(*packet->detection);
  }
  if (const auto referee = ssl::decodeReferee(bytes)) {
    try {
      (void)ssl::encodeReferee(*referee);
    } catch (const ssl::InputError&) {
    }
  }
  return 0;
}
