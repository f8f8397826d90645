#include "ssltool/logfile/log_record.hpp"

#include <algorithm>
#include <chrono>

namespace ssl {

std::vector<RecordSource> defaultRecordSources() {
  return {{LogMessageType::kVision2014, kVisionEndpoint},
          {LogMessageType::kReferee, kRefereeEndpoint},
          {LogMessageType::kTracker, kTrackerEndpoint}};
}

RecordReceivers openRecordReceivers(const std::vector<RecordSource>& sources) {
  RecordReceivers input;
  input.sources = sources;
  input.receivers.reserve(sources.size());
  for (const RecordSource& source : sources) input.receivers.emplace_back(source.endpoint);
  return input;
}

RecordStats recordLog(RecordReceivers& input, LogWriter& writer, const std::atomic<bool>& stop,
                      const std::function<void(const RecordStats&)>& on_progress) {
  const std::vector<RecordSource>& sources = input.sources;
  std::vector<UdpReceiver>& receivers = input.receivers;

  RecordStats stats;
  stats.received_by_source.assign(sources.size(), 0);
  std::vector<bool> ready;

  Datagram datagram;
  // One burst: what every ready socket holds, written in the order of its kernel receive times
  // (sockets drained one after the other would interleave two sources out of order).
  std::vector<LogMessage> burst;
  constexpr std::chrono::milliseconds kPollSlice(100);
  constexpr std::size_t kMaxBurstPerSocket = 1024;  // datagrams; a burst holds at most 64 MiB a socket
  while (!stop.load()) {
    waitReadable(receivers, kPollSlice, ready);  // none ready on a timeout or a signal: the loop condition decides
    burst.clear();
    for (std::size_t i = 0; i < receivers.size(); ++i) {
      if (!ready[i]) continue;
      // What is queued on this socket, without waiting (a burst at most: a flood is read in bursts).
      for (std::size_t n = 0; n < kMaxBurstPerSocket && receivers[i].receive(datagram, std::chrono::milliseconds(0)); ++n) {
        ++stats.received;
        ++stats.received_by_source[i];
        LogMessage& message = burst.emplace_back();
        message.timestamp_ns = datagram.receive_time_ns;
        message.type = static_cast<std::int32_t>(sources[i].type);
        message.payload.swap(datagram.payload);
      }
    }
    if (burst.empty()) continue;
    std::stable_sort(burst.begin(), burst.end(),
                     [](const LogMessage& a, const LogMessage& b) { return a.timestamp_ns < b.timestamp_ns; });
    for (const LogMessage& message : burst) {
      writer.write(message);
      ++stats.written;
    }
    writer.flush();
    if (on_progress) on_progress(stats);
  }
  writer.flush();
  return stats;
}

}  // namespace ssl
