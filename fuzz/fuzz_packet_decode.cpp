// libFuzzer target: any bytes as each packet that our own code decodes (ssl-vision's wrapper, the
// game controller's referee message, the tracker's wrapper), with our message definitions
// (lib/protocol/proto), round-tripped, and where they decode, through the conversions to our SI types
// and back (lib/protocol/league_packets.hpp). The grSim and simulation-protocol messages have their
// own targets (fuzz_grsim, fuzz_sim_protocol). Must never crash, leak, hit undefined behaviour or hang.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/protocol/league_packets.hpp"
#include "proto/ssl_gc_referee_message.pb.h"
#include "proto/ssl_vision_wrapper.pb.h"
#include "proto/ssl_vision_wrapper_tracked.pb.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = ssl::fuzz::asText(data, size);
  ssl::fuzz::decodeRoundTrip<SSL_WrapperPacket>(bytes);
  ssl::fuzz::decodeRoundTrip<Referee>(bytes);
  ssl::fuzz::decodeRoundTrip<TrackerWrapperPacket>(bytes);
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
