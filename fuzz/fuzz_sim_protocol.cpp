// libFuzzer target: any bytes as each message of the league's simulation protocol
// (lib/protocol/proto/ssl_simulation_*.proto): what a client sends (SimulatorCommand with its control
// and config, RobotControl, the synchronous SimulationSyncRequest) and what the simulator answers
// (SimulatorResponse, RobotControlResponse, SimulationSyncResponse), decoded as our receivers decode
// (ssl::parseWhole) and round-tripped. lib/protocol has no conversion of these to SI types yet, so
// the messages' own parsing is what is fuzzed. Must never crash, leak, hit undefined behaviour or hang.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "proto/ssl_simulation_control.pb.h"
#include "proto/ssl_simulation_robot_control.pb.h"
#include "proto/ssl_simulation_robot_feedback.pb.h"
#include "proto/ssl_simulation_synchronous.pb.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = ssl::fuzz::asText(data, size);
  ssl::fuzz::decodeRoundTrip<SimulatorCommand>(bytes);
  ssl::fuzz::decodeRoundTrip<SimulatorResponse>(bytes);
  ssl::fuzz::decodeRoundTrip<RobotControl>(bytes);
  ssl::fuzz::decodeRoundTrip<RobotControlResponse>(bytes);
  ssl::fuzz::decodeRoundTrip<SimulationSyncRequest>(bytes);
  ssl::fuzz::decodeRoundTrip<SimulationSyncResponse>(bytes);
  return 0;
}
