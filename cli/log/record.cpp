// ssltool log record: vision, referee and tracker multicast written into a log until Ctrl-C.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/log/verbs.hpp"
#include "cli/progress.hpp"
#include "cli/stop_signal.hpp"
#include "ssltool/logfile/log_record.hpp"
#include "ssltool/logfile/ssl_log.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string file;
  std::string vision = "224.5.23.2:10006";
  std::string referee = "224.5.23.1:10003";
  std::string tracker = "224.5.23.2:10010";
  std::string interface_name;  ///< empty: each group's own @IFACE, else the system's choice
  bool no_tracker = false;
};

void run(const Options& o) {
  std::vector<RecordSource> sources;
  auto add = [&](LogMessageType type, const std::string& text, const UdpEndpoint& defaults, const char* option) {
    UdpEndpoint endpoint = parseEndpoint(text, defaults, option);
    if (!o.interface_name.empty() && endpoint.interface_address.empty()) endpoint.interface_address = o.interface_name;
    sources.push_back({type, endpoint});
  };
  add(LogMessageType::kVision2014, o.vision, kVisionEndpoint, "--vision");
  add(LogMessageType::kReferee, o.referee, kRefereeEndpoint, "--referee");
  if (!o.no_tracker) add(LogMessageType::kTracker, o.tracker, kTrackerEndpoint, "--tracker");

  RecordReceivers input = openRecordReceivers(sources);  // bound before the file is touched
  LogWriter writer(o.file);
  std::optional<StopOnSignal> stop;
  stop.emplace();
  ProgressLine progress(ProgressLine::Finish::kNewline);
  fmt::print(stderr, "{}: recording", o.file);
  for (const RecordSource& s : sources) fmt::print(stderr, " {} {}", logMessageTypeName(static_cast<std::int32_t>(s.type)), toString(s.endpoint));
  fmt::print(stderr, " until Ctrl-C\n");
  const RecordStats stats = recordLog(input, writer, stop->flag(), [&](const RecordStats& so_far) {
    if (progress.enabled()) progress.draw(fmt::format("{} packets received, {} written", so_far.received, so_far.written));
  });
  writer.close();
  stop.reset();
  progress.finish();
  std::string by_source;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    by_source += fmt::format("{}{} {}", i == 0 ? "" : ", ", logMessageTypeName(static_cast<std::int32_t>(sources[i].type)),
                             stats.received_by_source[i]);
  }
  fmt::print("{}: {} packets received, {} written ({})\n", o.file, stats.received, stats.written, by_source);
}

}  // namespace

Runner attachLogRecord(CLI::App& verb) {
  auto o = std::make_shared<Options>();
  verb.add_option("FILE", o->file, "The log to write (gzip when it ends in .gz)")->required();
  verb.add_option("--vision", o->vision, "Vision group ADDR:PORT[@IFACE]")->capture_default_str();
  verb.add_option("--referee", o->referee, "Referee group ADDR:PORT[@IFACE]")->capture_default_str();
  CLI::Option* tracker =
      verb.add_option("--tracker", o->tracker, "Tracker group ADDR:PORT[@IFACE]")->capture_default_str();
  verb.add_flag("--no-tracker", o->no_tracker, "Do not join the tracker group")->excludes(tracker);
  verb.add_option("--interface", o->interface_name, "Network interface (name or IPv4 address) for all groups");
  return [o](const Context&) { run(*o); };
}

}  // namespace ssl::cli
