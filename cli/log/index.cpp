// ssltool log index: the trailing index that lets players seek, appended (plain output).
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/log/verbs.hpp"
#include "ssltool/logfile/ssl_log.hpp"

namespace ssl::cli {
namespace {

struct Options {
  std::string file;
  std::string out;  ///< empty: replace `file`
};

void run(const Options& o) {
  const std::string out = o.out.empty() ? o.file : o.out;
  writeIndexedLog(o.file, out);
  fmt::print(stderr, "{}: indexed\n", out);
}

}  // namespace

Runner attachLogIndex(CLI::App& verb) {
  auto o = std::make_shared<Options>();
  verb.add_option("FILE", o->file, "The log to index")->required();
  verb.add_option("--output", o->out, "Write the indexed log here instead of replacing FILE");
  return [o](const Context&) { run(*o); };
}

}  // namespace ssl::cli
