// A signal ends ssltool without leaving anything behind (issue #15, point 1): SIGINT and SIGTERM sent
// to a running heatmap, log export, log cut and log index, which must die of the signal (the shell's
// 128 + N) leaving no temporary (*.tmp.*) and no output. cli/main.cpp installs the handler;
// core/atomic_file.hpp lists the temporaries it removes.
//
// The runs are caught while their temporaries exist: a heatmap of millions of cells (it would take a
// minute; it is signalled within milliseconds of opening its four files), and the log verbs reading
// a FIFO that the test fills with half of a log made by `log generate`, then holds open.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "support/files.hpp"
#include "support/run_ssltool.hpp"
#include "support/temp_dir.hpp"

namespace ssl::test {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

/// The names in `dir` (none when it does not exist).
std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(dir, ignored)) names.push_back(entry.path().filename().string());
  return names;
}

std::size_t temporariesIn(const fs::path& dir) {
  std::size_t n = 0;
  for (const std::string& name : namesIn(dir)) n += name.find(".tmp.") != std::string::npos ? 1 : 0;
  return n;
}

/// Waits until `dir` holds `count` temporaries; false after `timeout`.
bool waitForTemporaries(const fs::path& dir, std::size_t count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (temporariesIn(dir) < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

/// The FIFO's write end once a reader has opened it (-1 after `timeout`), blocking from then on.
int openFifoForWriting(const fs::path& fifo, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0) {
      ::fcntl(fd, F_SETFL, 0);
      return fd;
    }
    if (errno != ENXIO || std::chrono::steady_clock::now() > deadline) return -1;  // ENXIO: no reader yet
    std::this_thread::sleep_for(1ms);
  }
}

/// SIGPIPE ignored while it lives: a write to a FIFO whose reader died fails instead of killing the test.
class SigpipeIgnored {
 public:
  SigpipeIgnored() { ::sigaction(SIGPIPE, nullptr, &old_); ::signal(SIGPIPE, SIG_IGN); }
  ~SigpipeIgnored() { ::sigaction(SIGPIPE, &old_, nullptr); }
  SigpipeIgnored(const SigpipeIgnored&) = delete;
  SigpipeIgnored& operator=(const SigpipeIgnored&) = delete;

 private:
  struct sigaction old_ {};
};

const char* nameOf(int signal_number) { return signal_number == SIGINT ? "SIGINT" : "SIGTERM"; }

}  // namespace

TEST_CASE("SIGINT or SIGTERM during a heatmap leaves none of its files", "[cli][heatmap][signal]") {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    CAPTURE(nameOf(signal_number));
    const TempDir tmp("signal_heatmap");
    const fs::path out = tmp.path() / "maps";
    // 2641 x 1921 cells on one thread: about a minute unless signalled.
    BackgroundSsltool run({"heatmap", "--backend", "omp", "--threads", "1", "--full-field", "--res", "0.005",
                           "--ball-vel", "1,1", "--out", out.string()});
    REQUIRE(waitForTemporaries(out, 4, 20s));  // the map's four files, opened before its compute
    run.signal(signal_number);
    CHECK(run.wait(20s) == 128 + signal_number);
    CHECK(run.err().empty());
    CHECK(namesIn(out).empty());  // no temporary, no PNG, SVG, CSV or JSON
  }
}

TEST_CASE("SIGINT or SIGTERM during log export, cut or index leaves no file", "[cli][log][signal]") {
  const TempDir tmp("signal_log");
  const fs::path log = tmp.path() / "in.log";
  REQUIRE(runSsltool("log generate --duration 4 " + log.string()).exit_code == 0);
  const std::string bytes = readFile(log);
  const std::string half = bytes.substr(0, bytes.size() / 2);
  const SigpipeIgnored sigpipe_ignored;
  for (const char* verb : {"export", "cut", "index"}) {
    for (const int signal_number : {SIGINT, SIGTERM}) {
      CAPTURE(verb, nameOf(signal_number));
      const TempDir dir("signal_log_verb");
      const fs::path fifo = dir.path() / "pipe.log";
      REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
      const fs::path out = dir.path() / "out";
      fs::create_directory(out);
      const std::string target = (out / (std::string(verb) == "export" ? "states.jsonl" : "new.log")).string();
      std::vector<std::string> args = {"log", verb, fifo.string()};
      if (std::string(verb) == "export") args.insert(args.end(), {"--jsonl", "--output", target});
      if (std::string(verb) == "cut") args.insert(args.end(), {target, "--from", "0", "--to", "100"});
      if (std::string(verb) == "index") args.insert(args.end(), {"--output", target});
      BackgroundSsltool run(args);
      const int fd = openFifoForWriting(fifo, 20s);
      REQUIRE(fd >= 0);
      // Half a log, then nothing: the verb waits for more, its temporary open.
      CHECK(::write(fd, half.data(), half.size()) == static_cast<ssize_t>(half.size()));
      CHECK(waitForTemporaries(out, 1, 20s));
      run.signal(signal_number);
      CHECK(run.wait(20s) == 128 + signal_number);
      ::close(fd);
      CHECK(run.err().empty());
      CHECK(namesIn(out).empty());
    }
  }
}

}  // namespace ssl::test
