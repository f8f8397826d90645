#include "support/run_ssltool.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {

RunResult runSsltool(const std::string& args) {
  const TempDir dir("run");  // the child's stdout and stderr
  const std::string out = dir.string() + "/stdout";
  const std::string err = dir.string() + "/stderr";
  const std::string command = std::string("'") + SSLTOOL_BINARY + "' " + args + " </dev/null >'" + out + "' 2>'" + err + "'";
  // fork and exec rather than std::system, so that wait4 gives this one command's resource usage.
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("runSsltool: fork failed");
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  while (::wait4(pid, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw std::runtime_error("runSsltool: wait4 failed");
  }
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = readFile(out);
  result.err = readFile(err);
  result.peak_rss_kb = usage.ru_maxrss;
  return result;
}

}  // namespace ssl::test
