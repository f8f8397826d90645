// ssltool heatmap: pursuit-time maps over a grid on the OpenMP or CUDA backend (the paper's Fig. 6).
//
// Its issue, #4, has not landed yet: the subcommand parses the shared options, so a bad
// --params file is refused like everywhere else, then says it has not landed and exits 1.
#include "cli/command.hpp"

namespace ssl::cli {

Runner attachHeatmap(CLI::App& app) {
  app.footer("This subcommand has not landed yet: issue #4.");
  return notLanded("heatmap", "#4");
}

}  // namespace ssl::cli
