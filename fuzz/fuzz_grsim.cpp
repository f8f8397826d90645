// libFuzzer target: any bytes as each grSim packet (lib/protocol/proto/grSim_*.proto): the packet a
// client sends (grSim_Packet: robot commands and replacements) and the robot status grSim sends back
// (Robots_Status), decoded as our receivers decode (ssl::parseWhole) and round-tripped. lib/protocol
// has no conversion of these to SI types yet, so the messages' own parsing is what is fuzzed. Must
// never crash, leak, hit undefined behaviour or hang.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "proto/grSim_Packet.pb.h"
#include "proto/grSim_Robotstatus.pb.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = ssl::fuzz::asText(data, size);
  ssl::fuzz::decodeRoundTrip<grSim_Packet>(bytes);
  ssl::fuzz::decodeRoundTrip<Robots_Status>(bytes);
  return 0;
}
