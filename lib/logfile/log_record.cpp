#include "ssltool/logfile/log_record.hpp"

#include <poll.h>

#include <cerrno>
#include <chrono>
#include <system_error>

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
  std::vector<pollfd> fds(receivers.size());
  for (std::size_t i = 0; i < receivers.size(); ++i) fds[i] = pollfd{receivers[i].fd(), POLLIN, 0};

  Datagram datagram;
  LogMessage message;
  constexpr int kPollSliceMs = 100;
  while (!stop.load()) {
    const int ready = ::poll(fds.data(), fds.size(), kPollSliceMs);
    if (ready < 0) {
      if (errno == EINTR) continue;  // a signal: the loop condition decides
      throw std::system_error(errno, std::generic_category(), "log record: poll");
    }
    if (ready == 0) continue;
    bool wrote = false;
    for (std::size_t i = 0; i < receivers.size(); ++i) {
      if ((fds[i].revents & POLLIN) == 0) continue;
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
