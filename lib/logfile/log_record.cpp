#include "ssltool/logfile/log_record.hpp"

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
  LogMessage message;
  constexpr std::chrono::milliseconds kPollSlice(100);
  while (!stop.load()) {
    waitReadable(receivers, kPollSlice, ready);  // none ready on a timeout or a signal: the loop condition decides
    bool wrote = false;
    for (std::size_t i = 0; i < receivers.size(); ++i) {
      if (!ready[i]) continue;
      // Drain what is queued on this socket without waiting.
      while (receivers[i].receive(datagram, std::chrono::milliseconds(0))) {
        ++stats.received;
        ++stats.received_by_source[i];
        message.timestamp_ns = datagram.receive_time_ns;
        message.type = static_cast<std::int32_t>(sources[i].type);
        message.payload.swap(datagram.payload);
        writer.write(message);
        message.payload.swap(datagram.payload);
        ++stats.written;
        wrote = true;
      }
    }
    if (wrote) {
      writer.flush();
      if (on_progress) on_progress(stats);
    }
  }
  writer.flush();
  return stats;
}

}  // namespace ssl
