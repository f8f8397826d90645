// ssltool log: SSL log files — info, cut, index, record, export (through the tracker) and generate
// (the sample log), one verb a file beside this one.
//
// `log info` and `log export` exit 2 for a file that is not a log and 1 for damage after a valid
// start, their output (the report; the states before the damage) written first in the damaged case.
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/command.hpp"
#include "cli/log/verbs.hpp"

namespace ssl::cli {

Runner attachLog(CLI::App& app) {
  // In the order `ssltool log --help` lists them.
  static constexpr std::array kVerbs = {
      Command{"info", "What a log holds: messages, cameras, robots, referee, geometry", attachLogInfo},
      Command{"cut", "Copy the messages between two times into a new log", attachLogCut},
      Command{"index", "Append the trailing index that lets players seek (plain output)", attachLogIndex},
      Command{"record", "Record vision, referee and tracker multicast into a log until Ctrl-C", attachLogRecord},
      Command{"export", "Track a log's detections into world states, as JSON Lines", attachLogExport},
      Command{"generate", "Write the sample log: a scripted scene through the camera model", attachLogGenerate},
  };
  app.require_subcommand(1, 1);
  std::vector<std::pair<CLI::App*, Runner>> verbs;
  for (const Command& v : kVerbs) {
    CLI::App* verb = app.add_subcommand(std::string(v.name), std::string(v.summary));
    verbs.emplace_back(verb, v.attach(*verb));
  }
  return [verbs = std::move(verbs)](const Context& ctx) {
    for (const auto& [verb, run] : verbs) {
      if (verb->parsed()) run(ctx);
    }
  };
}

}  // namespace ssl::cli
