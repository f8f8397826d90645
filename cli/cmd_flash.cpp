// ssltool flash: firmware and parameters to robots.
//
// Its issue, #21, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachFlash(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue #21.");
  return notLanded("flash", "#21");
}

}  // namespace ssl::cli
