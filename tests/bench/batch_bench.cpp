// Whole-process benchmark of the batch paths (issue #15, points 3 and 6): the built binary, input
// file to output file, as a user runs it.
//   BM_PredictInput     `ssltool predict --input` of 100,000 random scenarios (predict_bench's,
//                       tests/support/random_scenarios.hpp, seed 42)
//   BM_PossessionInput  `ssltool possession --input` of 20,000 random 11 v 11 states (possession_bench's,
//                       tests/support/random_world_states.hpp, seed 7)
//   BM_PossessionMatch  the same over a 10-minute match: 36,000 states at 60 Hz (seed 11), for its
//                       peak memory
// on one thread and on all (--threads N). The inputs are JSON Lines with every digit (nlohmann's
// dump, as log export writes them), made once in a temporary folder (removed at exit), one line at
// a time so that this process stays small: a child's peak RSS counts what this process holds when it
// starts one. Each iteration is one run of the binary (posix_spawn, wait4): wall time, and counters
// lines/s, the child's CPU seconds (cpu_s, all threads) and peak resident memory (peak_rss_MB, MiB).
// SSL_BENCH_BINARY=PATH times another build of ssltool on the same inputs (the code before a change).
// Usage: build/bench/batch_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench_main.hpp"
#include "ssltool/core/world_state_json.hpp"
#include "support/random_scenarios.hpp"
#include "support/random_world_states.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace ssl {
namespace {

/// The inputs, written on first use.
struct Inputs {
  test::TempDir dir{"batch_bench"};
  std::string scenarios = dir.string() + "/scenarios.jsonl";
  std::string states = dir.string() + "/states.jsonl";
  std::string match = dir.string() + "/match.jsonl";
  std::string output = dir.string() + "/out.jsonl";

  Inputs() {
    {
      std::mt19937_64 rng(42);
      std::ofstream out(scenarios, std::ios::binary);
      for (int i = 0; i < 100000; ++i) {
        const PursuitScenario sc = test::randomScenario(rng);
        const auto pair = [](const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); };
        out << nlohmann::json{{"ball_pos", pair(sc.ball_pos)}, {"ball_vel", pair(sc.ball_vel)},
                              {"robot_pos", pair(sc.robot_pos)}, {"robot_vel", pair(sc.robot_vel)}}
                   .dump()
            << '\n';
      }
    }
    writeStates(states, 20000, 7, 0.0);
    writeStates(match, 36000, 11, 1.0 / 60.0);
  }

  // `n` random states of `seed`; with dt > 0 their times are i·dt (a match), else 0.
  static void writeStates(const std::string& path, int n, std::uint64_t seed, double dt) {
    std::mt19937_64 rng(seed);
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < n; ++i) {
      WorldState state = test::randomWorldState(rng);
      state.t = dt * i;
      out << toJson(state).dump() << '\n';
    }
  }
};

const Inputs& inputs() {
  static const auto made = std::make_unique<Inputs>();
  return *made;
}

struct Run {
  int status = -1;
  double cpu_s = 0;
  double peak_rss_mib = 0;
};

/// Runs the binary with `args`, stdout and stderr to /dev/null.
Run runBinary(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  const char* other = std::getenv("SSL_BENCH_BINARY");
  std::string binary = other != nullptr && *other != '\0' ? other : SSLTOOL_BINARY;
  argv.push_back(binary.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  Run run;
  if (posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ) == 0) {
    struct rusage usage {};
    while (wait4(pid, &run.status, 0, &usage) < 0 && errno == EINTR) {
    }
    run.cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    run.peak_rss_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  }
  posix_spawn_file_actions_destroy(&actions);
  return run;
}

std::size_t linesIn(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

/// Args: lines, threads. `command` and `input` name what runs.
void timeRuns(benchmark::State& state, const std::string& command, const std::string& input) {
  const Inputs& in = inputs();
  const auto lines = static_cast<std::size_t>(state.range(0));
  const std::string threads = std::to_string(state.range(1));
  double cpu_s = 0, peak = 0;
  for (auto _ : state) {
    const Run run = runBinary({command, "--input", input, "--output", in.output, "--threads", threads});
    if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0) {
      state.SkipWithError("ssltool failed");
      break;
    }
    cpu_s += run.cpu_s;
    peak = std::max(peak, run.peak_rss_mib);
  }
  if (linesIn(in.output) != lines) state.SkipWithError("not one output line per input line");
  state.counters["lines"] = benchmark::Counter(static_cast<double>(lines), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["cpu_s"] = benchmark::Counter(cpu_s, benchmark::Counter::kAvgIterations);
  state.counters["peak_rss_MB"] = peak;
}

void BM_PredictInput(benchmark::State& state) { timeRuns(state, "predict", inputs().scenarios); }
void BM_PossessionInput(benchmark::State& state) { timeRuns(state, "possession", inputs().states); }
void BM_PossessionMatch(benchmark::State& state) { timeRuns(state, "possession", inputs().match); }

void linesAndThreads(benchmark::internal::Benchmark* b, int lines) {
  for (int threads : bench::threadCounts()) b->Args({lines, threads});
  b->ArgNames({"lines", "threads"});
  bench::withWorst(b);
  b->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(1);
}

BENCHMARK(BM_PredictInput)->Apply([](auto* b) { linesAndThreads(b, 100000); });
BENCHMARK(BM_PossessionInput)->Apply([](auto* b) { linesAndThreads(b, 20000); });
BENCHMARK(BM_PossessionMatch)->Apply([](auto* b) { linesAndThreads(b, 36000); });

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
