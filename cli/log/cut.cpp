// ssltool log cut: the messages between two receive times, copied into a new log.
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/log/verbs.hpp"
#include "cli/options.hpp"
#include "ssltool/logfile/log_summary.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string file;
  std::string out;
  double from_s = 0;  ///< [s] after the log's first message
  double to_s = 0;    ///< [s] after the log's first message
};

void run(const Options& o) {
  const std::uint64_t written = cutLog(o.file, o.out, o.from_s, o.to_s);
  fmt::print(stderr, "{}: {} messages from {} s to {} s written\n", o.out, written, o.from_s, o.to_s);
}

}  // namespace

Runner attachLogCut(CLI::App& verb) {
  auto o = std::make_shared<Options>();
  verb.add_option("FILE", o->file, "The log to cut")->required();
  verb.add_option("OUT", o->out, "The new log (gzip when it ends in .gz)")->required();
  verb.add_option("--from", o->from_s, "Start, seconds after the log's first message")
      ->required()
      ->transform(numberIn<double>(atLeast(0.0, "s")));
  verb.add_option("--to", o->to_s, "End, seconds after the log's first message (>= --from)")
      ->required()
      ->transform(numberIn<double>(atLeast(0.0, "s")));
  return [o](const Context&) { run(*o); };
}

}  // namespace ssl::cli
