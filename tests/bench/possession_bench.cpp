// Benchmark of ssltool possession: frames per second for 11 v 11 (22 robots, both predictions each,
// one goalie per team left out), on one thread and on all, over random world states (Division A,
// ball up to 5 m/s, robots up to 2 m/s, tests/support/random_world_states.hpp), with the default
// opponent profile. Prints mean, spread and worst of the repetitions and the predictions (one robot,
// one method) run per frame; verdict-22 puts the goalies in the race too (all 22 robots), and
// all-robots predicts every robot with both methods (no pruning) for comparison. Frames per
// CPU-second (process CPU time of all threads, OpenMP's waiting included; the best repetition)
// says what a core does when the machine is shared.
// Usage: build/bench/possession_bench [frames=20000] [repetitions=5]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench_stats.hpp"
#include "ssltool/predict/possession.hpp"
#include "ssltool/params/params.hpp"
#include "support/random_world_states.hpp"

namespace {

using namespace ssl;

struct Run {
  bench::Stats rate;           // frames/s, wall clock
  double cpu_rate;             // frames per CPU-second of the process (all threads), best repetition
  double predicted_per_frame;  // single-method predictions per frame
};

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

Run measure(const Params& params, const OpponentProfile& opponent, const std::vector<WorldState>& states,
            const PossessionOptions& options, int threads, int reps) {
  std::vector<double> rates;
  double cpu_rate = 0;
  long predicted = 0;
  for (int r = 0; r < reps; ++r) {
    const double c0 = cpuSeconds();
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<PossessionResult> results = predictPossessionBatch(params, params.possession, opponent, states, options, threads);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(static_cast<double>(states.size()) / s);
    cpu_rate = std::max(cpu_rate, static_cast<double>(states.size()) / (cpuSeconds() - c0));
    predicted = 0;
    for (const PossessionResult& res : results) predicted += res.predictions;
  }
  return {bench::summarize(rates, bench::Worst::kSmallest), cpu_rate,
          static_cast<double>(predicted) / static_cast<double>(states.size())};
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 20000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  const Params params = Params::defaults();
  const OpponentProfile opponent = loadOpponentProfile("default");
  const std::vector<WorldState> states = test::randomWorldStates(n, 7);
  const int all = omp_get_max_threads();
  std::printf("possession benchmark: %zu random 11 v 11 frames, fast method, opponent profile %s, %d repetitions\n",
              n, opponent.name.c_str(), reps);
  std::printf("%-12s %8s %18s %12s %12s %16s %22s\n", "mode", "threads", "frames/s (mean)", "stddev", "worst",
              "frames/CPU-s", "predictions/frame");
  // The same frames with the goalies in the race too: all 22 robots predicted.
  std::vector<WorldState> no_goalies = states;
  for (WorldState& s : no_goalies) {
    for (RobotState& r : s.robots) r.goalie = false;
  }
  struct Case {
    const char* name;
    const std::vector<WorldState>* frames;
    bool all_robots;
  };
  for (const Case& c : {Case{"verdict", &states, false}, Case{"verdict-22", &no_goalies, false},
                        Case{"all-robots", &states, true}}) {
    PossessionOptions options;
    options.all_robots = c.all_robots;
    for (int threads : {1, all}) {
      const Run run = measure(params, opponent, *c.frames, options, threads, reps);
      std::printf("%-12s %8d %18.0f %12.0f %12.0f %16.0f %22.2f\n", c.name, threads, run.rate.mean, run.rate.stddev,
                  run.rate.worst, run.cpu_rate, run.predicted_per_frame);
      if (all == 1) break;
    }
  }
  return 0;
}
