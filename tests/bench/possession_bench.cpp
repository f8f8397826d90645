// Benchmark of ssltool possession: frames per second for 11 v 11 (22 robots, both predictions each,
// one goalie per team left out), on one thread and on all, over 20,000 random world states
// (Division A, ball up to 5 m/s, robots up to 2 m/s, tests/support/random_world_states.hpp), with the
// default opponent profile, fast method.
// Each iteration decides every frame. Counters: frames/s (wall clock) and the predictions (one
// robot, one method) run per frame. verdict-22 puts the goalies in the race too (all 22 robots), and
// all-robots predicts every robot with both methods (no pruning), for comparison. The CPU column is
// the process's CPU time, all threads and OpenMP's waiting included: frames / CPU = frames per
// CPU-second, what a core does when the machine is shared.
// BM_PossessionJson times the JSON phases of `possession --input` on one thread, per line of the
// same 20,000 states: parse (WorldStateParser, simdjson), parse_nlohmann (json::parse and
// worldStateFromJson, the reader before issue #15) and write (appendPossessionJson, rounded);
// lines per CPU second (this thread's). tests/bench/batch_bench.cpp times the whole process.
// Usage: build/bench/possession_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <cstddef>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include <nlohmann/json.hpp>

#include "ssltool/core/world_state_json.hpp"
#include "ssltool/predict/possession.hpp"
#include "ssltool/predict/possession_json.hpp"
#include "ssltool/params/params.hpp"
#include "support/random_world_states.hpp"

namespace ssl {
namespace {

enum class Mode { kVerdict, kVerdict22, kAllRobots };

/// Args: frames, threads.
void BM_Possession(benchmark::State& state, Mode mode) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const Params params = Params::defaults();
  const OpponentProfile opponent = loadOpponentProfile("default");
  std::vector<WorldState> states = test::randomWorldStates(n, 7);
  if (mode == Mode::kVerdict22) {  // the same frames with the goalies in the race too
    for (WorldState& s : states) {
      for (RobotState& r : s.robots) r.goalie = false;
    }
  }
  PossessionOptions options;
  options.all_robots = mode == Mode::kAllRobots;
  std::vector<PossessionResult> results;
  for (auto _ : state) {
    results = predictPossessionBatch(params, params.possession, opponent, states, options, threads);
    benchmark::DoNotOptimize(results.data());
  }
  long predicted = 0;
  for (const PossessionResult& r : results) predicted += r.predictions;
  state.counters["frames"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["predictions/frame"] = static_cast<double>(predicted) / static_cast<double>(n);
}

void framesAndThreads(benchmark::internal::Benchmark* b) {
  for (int threads : bench::threadCounts()) b->Args({20000, threads});
  b->ArgNames({"frames", "threads"});
  bench::withWorst(b);
  b->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
}

enum class Phase { kParse, kParseNlohmann, kWrite };

void BM_PossessionJson(benchmark::State& state, Phase phase) {
  const Params params = Params::defaults();
  const std::vector<WorldState> states = test::randomWorldStates(20000, 7);
  std::vector<std::string> lines;
  for (const WorldState& s : states) lines.push_back(toJson(s).dump());
  const std::vector<PossessionResult> results =
      phase == Phase::kWrite
          ? predictPossessionBatch(params, params.possession, loadOpponentProfile("default"), states, {}, 0)
          : std::vector<PossessionResult>{};
  WorldStateParser parser;
  std::string out;
  for (auto _ : state) {
    double check = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (phase == Phase::kParse) {
        check += static_cast<double>(parser.parse(lines[i], "").robots.size());
      } else if (phase == Phase::kParseNlohmann) {
        check += static_cast<double>(worldStateFromJson(nlohmann::json::parse(lines[i]), "").robots.size());
      } else {
        out.clear();
        appendPossessionJson(out, results[i], states[i].t);
        check += static_cast<double>(out.size());
      }
    }
    benchmark::DoNotOptimize(check);
  }
  state.counters["lines"] = benchmark::Counter(static_cast<double>(lines.size()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(BM_PossessionJson, parse, Phase::kParse)->Apply(bench::withWorst)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PossessionJson, parse_nlohmann, Phase::kParseNlohmann)->Apply(bench::withWorst)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PossessionJson, write, Phase::kWrite)->Apply(bench::withWorst)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_Possession, verdict, Mode::kVerdict)->Apply(framesAndThreads);
BENCHMARK_CAPTURE(BM_Possession, verdict-22, Mode::kVerdict22)->Apply(framesAndThreads);
BENCHMARK_CAPTURE(BM_Possession, all-robots, Mode::kAllRobots)->Apply(framesAndThreads);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
