// ssltool possession: which team gets the ball, per frame, from world states or logs.
//
// Its issue, #9, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachPossession(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue #9.");
  return notLanded("possession", "#9");
}

}  // namespace ssl::cli
