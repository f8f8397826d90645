#include "support/run_ssltool.hpp"

#include <sys/resource.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>
#include <cstdlib>
#include <system_error>
#include <thread>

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

BackgroundSsltool::BackgroundSsltool(const std::vector<std::string>& args) {
  const std::string out = dir_.string() + "/stdout";
  const std::string err = dir_.string() + "/stderr";
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t all, none;
  sigfillset(&all);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attributes, &all);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<std::string> strings = {SSLTOOL_BINARY};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int error = posix_spawn(&pid_, SSLTOOL_BINARY, &files, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) throw std::system_error(error, std::generic_category(), "cannot start " SSLTOOL_BINARY);
}

BackgroundSsltool::~BackgroundSsltool() {
  if (!reaped_) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

void BackgroundSsltool::signal(int signal_number) const { ::kill(pid_, signal_number); }

int BackgroundSsltool::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (true) {
    const pid_t got = ::waitpid(pid_, &status, WNOHANG);
    if (got == pid_) break;
    if (got < 0 && errno != EINTR) return -1;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      reaped_ = true;
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  reaped_ = true;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string BackgroundSsltool::err() const { return readFile(dir_.path() / "stderr"); }
std::string BackgroundSsltool::out() const { return readFile(dir_.path() / "stdout"); }

}  // namespace ssl::test
