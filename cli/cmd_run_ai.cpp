// ssltool run-ai: the strategy stack on the built-in simulator or the league's UDP protocols.
//
// Its issue, not filed yet, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachRunAi(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue not filed yet.");
  return notLanded("run-ai", "not filed yet");
}

}  // namespace ssl::cli
