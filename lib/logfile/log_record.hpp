// Recording the league's multicast traffic into an SSL log: the library side of `ssltool log record`.
//
// One receiver per source (vision, referee, tracker), polled together; every datagram is written as
// a message of its source's type with its kernel receive time, a burst (what the ready sockets hold,
// up to 1,024 datagrams each) in the order of those times, and the file is flushed after each
// burst, so a recorder killed at any moment loses at most the burst in hand. Payloads are written
// as received (not parsed): a recorder must not drop what a later tool may understand.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ssltool/logfile/ssl_log.hpp"
#include "ssltool/net/udp.hpp"

namespace ssl {

struct RecordSource {
  LogMessageType type = LogMessageType::kVision2014;
  UdpEndpoint endpoint;
};

/// The league's defaults: vision 224.5.23.2:10006, referee 224.5.23.1:10003, tracker 224.5.23.2:10010.
std::vector<RecordSource> defaultRecordSources();

struct RecordStats {
  std::uint64_t received = 0;  ///< datagrams received, all sources
  std::uint64_t written = 0;   ///< messages written (equal to received unless the writer failed)
  std::vector<std::uint64_t> received_by_source;  ///< in the order of the sources
};

/// The sources with their receivers bound and joined: what recordLog reads.
struct RecordReceivers {
  std::vector<RecordSource> sources;
  std::vector<UdpReceiver> receivers;  ///< one per source, in the same order
};

/// Binds and joins a receiver for each source. Done before the output file is opened, so that a bad
/// interface or a port in use fails before anything is written (an existing log stays as it was).
/// @throws InputError for a bad endpoint; std::system_error when a socket fails.
RecordReceivers openRecordReceivers(const std::vector<RecordSource>& sources);

/// Records until `stop` becomes true (checked at least every 100 ms; a signal handler may set it).
/// `on_progress` (may be empty) is called after each burst with the counts so far.
/// @throws std::system_error when a socket fails; std::runtime_error when the file cannot be written.
RecordStats recordLog(RecordReceivers& input, LogWriter& writer, const std::atomic<bool>& stop,
                      const std::function<void(const RecordStats&)>& on_progress = {});

}  // namespace ssl
