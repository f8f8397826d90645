#include "support/run_ssltool.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {

RunResult runSsltool(const std::string& args) {
  const TempDir dir("run");  // the child's stdout and stderr
  const std::string out = dir.string() + "/stdout";
  const std::string err = dir.string() + "/stderr";
  const std::string command = std::string("'") + SSLTOOL_BINARY + "' " + args + " </dev/null >'" + out + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(out);
  result.err = readFile(err);
  return result;
}

}  // namespace ssl::test
