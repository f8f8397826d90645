// ssltool predict: ball pursuit and interception prediction (the paper's Algorithm 1).
//
// Its issue, #3, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachPredict(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue #3.");
  return notLanded("predict", "#3");
}

}  // namespace ssl::cli
