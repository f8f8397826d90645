// Whole-process benchmarks (issue #15, point 6): the built ssltool run as a user runs it, timed from
// its start to its exit (loading, parameters, input, compute, output files written and renamed),
// in a temporary folder removed at exit. One iteration is one run; the time is wall clock
// (manual time, measured around the child process).
//
// BM_LogExport/precision:P: `ssltool log export --jsonl five.log.gz --output states.jsonl
// [--precision full]` of a 5-minute four-camera log, made once first by `ssltool log generate
// --duration 300 five.log.gz` (the sample log's scene through the camera model: 4 cameras at
// 75 Hz, referee and geometry packets, gzip; scripts/make-sample-log). Counters: x_real_time (the
// log's 300 s over the run's time) and output_MB (10^6 bytes).
// BM_Heatmap/threads:N: `ssltool heatmap --grid -3:3:-3:3 --res 0.01 --ball-vel 1,1 --backend omp
// --threads N --out maps` (a 6 x 6 m map at 1 cm, 601 x 601 cells, and its four files). Counter
// speedup (at 2 threads and more): the mean time on one thread, run before, over this run's time.
// SSLTOOL=PATH runs another binary (an older build, for a before-and-after table); a benchmark whose
// command that binary does not take reports an error.
// Usage: [SSLTOOL=PATH] build/bench/process_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "support/temp_dir.hpp"

namespace ssl {
namespace {

constexpr double kLogSeconds = 300;

/// The binary: $SSLTOOL, else the one built with the benchmark.
const std::string& ssltoolBinary() {
  static const std::string path = std::getenv("SSLTOOL") != nullptr ? std::getenv("SSLTOOL") : SSLTOOL_BINARY;
  return path;
}

/// Runs ssltool with `args`, stdin, stdout and stderr on /dev/null: its wall time [s], or a negative
/// number when it could not start or did not exit 0.
double runSsltool(const std::vector<std::string>& args) {
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  for (int fd = 0; fd <= 2; ++fd) posix_spawn_file_actions_addopen(&files, fd, "/dev/null", fd == 0 ? O_RDONLY : O_WRONLY, 0);
  std::vector<std::string> strings = {ssltoolBinary()};
  strings.insert(strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : strings) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  const int error = posix_spawn(&pid, ssltoolBinary().c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (error != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The folder of the benchmarks' files, with the 5-minute log made on first use.
struct Work {
  test::TempDir dir{"process_bench"};
  std::string log = dir.string() + "/five.log.gz";
  bool made = runSsltool({"log", "generate", "--duration", "300", log}) >= 0;
};

const Work& work() {
  static const Work w;
  return w;
}

/// Runs `args` once an iteration: the mean wall time [s], or a negative number (the state skipped)
/// when a run fails.
double timeRuns(benchmark::State& state, const std::vector<std::string>& args) {
  double total = 0;
  for (auto _ : state) {
    const double seconds = runSsltool(args);
    if (seconds < 0) {
      state.SkipWithError("ssltool failed (run the command by hand to see why)");
      return -1;
    }
    state.SetIterationTime(seconds);
    total += seconds;
  }
  return total / static_cast<double>(state.iterations());
}

/// Args: 0 rounded (the default), 1 --precision full.
void BM_LogExport(benchmark::State& state) {
  const Work& w = work();
  if (!w.made) {
    state.SkipWithError("ssltool log generate failed");
    return;
  }
  const std::string out = w.dir.string() + "/states.jsonl";
  std::vector<std::string> args = {"log", "export", "--jsonl", w.log, "--output", out};
  if (state.range(0) == 1) args.insert(args.end(), {"--precision", "full"});
  const double mean = timeRuns(state, args);
  if (mean < 0) return;
  state.counters["x_real_time"] = kLogSeconds / mean;
  state.counters["output_MB"] = static_cast<double>(std::filesystem::file_size(out)) * 1e-6;
}

/// Args: threads.
void BM_Heatmap(benchmark::State& state) {
  static double one_thread_total = 0;  // the means of the repetitions of threads:1, which runs first
  static double one_thread_repetitions = 0;
  const int threads = static_cast<int>(state.range(0));
  const std::string out = work().dir.string() + "/maps";
  const std::vector<std::string> args = {"heatmap", "--grid", "-3:3:-3:3", "--res", "0.01", "--ball-vel", "1,1",
                                         "--backend", "omp", "--threads", std::to_string(threads), "--out", out};
  const double mean = timeRuns(state, args);
  if (mean < 0) return;
  if (threads == 1) {
    one_thread_total += mean;
    one_thread_repetitions += 1;
  } else if (one_thread_repetitions > 0) {
    state.counters["speedup"] = one_thread_total / one_thread_repetitions / mean;
  }
}

void timed(benchmark::internal::Benchmark* b) {
  bench::withWorst(b);
  b->UseManualTime()->Unit(benchmark::kMillisecond);
}

void precisions(benchmark::internal::Benchmark* b) { b->Arg(0)->Arg(1)->ArgName("precision"); }

void threadCounts(benchmark::internal::Benchmark* b) {
  for (int threads : bench::threadCounts()) b->Arg(threads);
  b->ArgName("threads");
}

BENCHMARK(BM_LogExport)->Apply(precisions)->Apply(timed);
BENCHMARK(BM_Heatmap)->Apply(threadCounts)->Apply(timed);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
