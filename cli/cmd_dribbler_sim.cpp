// ssltool dribbler-sim: the 2-DOF dribbler contact model, its metrics, sweeps and figures.
//
// Its issue, #5, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachDribblerSim(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue #5.");
  return notLanded("dribbler-sim", "#5");
}

}  // namespace ssl::cli
