// Benchmark of ssltool predict: predictions per second of the scan and the fast search, on one
// thread and on all, over 100,000 random scenarios (Division A, ball up to 5 m/s, robot up to 2 m/s).
// Each iteration predicts the whole batch. Counters: predictions/s, the evaluations of T(t) per
// prediction (evals/pred), and on the scan the scenarios where the two methods disagree by more than
// Δt + t_thres (disagreements, of the batch). fast / scan is the ratio of their predictions/s.
// BM_PredictJson times the JSON phases of `predict --input` on one thread, per line of the same
// 100,000 scenarios: parse (ScenarioParser, simdjson), parse_nlohmann (json::parse and
// scenarioFromJson, the reader before issue #15) and write (appendResultJson, rounded); lines per
// CPU second (this thread's: robust on a shared machine).
// tests/bench/batch_bench.cpp times the whole process.
// Usage: build/bench/predict_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include <nlohmann/json.hpp>

#include "ssltool/predict/pursuit.hpp"
#include "ssltool/predict/scenario_json.hpp"
#include "ssltool/params/params.hpp"
#include "support/random_scenarios.hpp"

namespace ssl {
namespace {

void BM_PredictBatch(benchmark::State& state, SearchMethod method) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const Params params = Params::defaults();
  const std::vector<PursuitScenario> scenarios = test::randomScenarios(n, 42);
  std::vector<PursuitResult> results;
  for (auto _ : state) {
    results = predictBatch(params, scenarios, PredictMode::kPursuit, method, threads);
    benchmark::DoNotOptimize(results.data());
  }
  long evals = 0;
  for (const PursuitResult& r : results) evals += r.iterations;
  state.counters["predictions"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["evals/pred"] = static_cast<double>(evals) / static_cast<double>(n);
  if (method == SearchMethod::kScan) {  // untimed: the loop is over
    const std::vector<PursuitResult> fast = predictBatch(params, scenarios, PredictMode::kPursuit, SearchMethod::kFast, threads);
    const double tolerance = params.pursuit.dt + params.pursuit.t_thres;
    std::size_t disagree = 0;
    for (std::size_t i = 0; i < n; ++i) disagree += std::abs(fast[i].time - results[i].time) > tolerance;
    state.counters["disagreements"] = static_cast<double>(disagree);
  }
}

void scenariosAndThreads(benchmark::internal::Benchmark* b) {
  for (int threads : bench::threadCounts()) b->Args({100000, threads});
  b->ArgNames({"scenarios", "threads"});
}

enum class Phase { kParse, kParseNlohmann, kWrite };

void BM_PredictJson(benchmark::State& state, Phase phase) {
  const std::vector<PursuitScenario> scenarios = test::randomScenarios(100000, 42);
  std::vector<std::string> lines;
  const auto pair = [](const Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); };
  for (const PursuitScenario& sc : scenarios) {
    lines.push_back(nlohmann::json{{"ball_pos", pair(sc.ball_pos)}, {"ball_vel", pair(sc.ball_vel)},
                                   {"robot_pos", pair(sc.robot_pos)}, {"robot_vel", pair(sc.robot_vel)}}
                        .dump());
  }
  const std::vector<PursuitResult> results =
      phase == Phase::kWrite ? predictBatch(Params::defaults(), scenarios, PredictMode::kPursuit, SearchMethod::kFast, 0)
                             : std::vector<PursuitResult>{};
  ScenarioParser parser;
  std::string out;
  for (auto _ : state) {
    double check = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (phase == Phase::kParse) {
        check += parser.parse(lines[i], "").ball_vel.x();
      } else if (phase == Phase::kParseNlohmann) {
        check += scenarioFromJson(nlohmann::json::parse(lines[i]), "").ball_vel.x();
      } else {
        out.clear();
        appendResultJson(out, results[i], NumberPrecision::kRounded);
        check += static_cast<double>(out.size());
      }
    }
    benchmark::DoNotOptimize(check);
  }
  state.counters["lines"] = benchmark::Counter(static_cast<double>(lines.size()), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK_CAPTURE(BM_PredictJson, parse, Phase::kParse)->Apply(bench::withWorst)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PredictJson, parse_nlohmann, Phase::kParseNlohmann)->Apply(bench::withWorst)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PredictJson, write, Phase::kWrite)->Apply(bench::withWorst)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_PredictBatch, fast, SearchMethod::kFast)
    ->Apply(scenariosAndThreads)->Apply(bench::withWorst)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PredictBatch, scan, SearchMethod::kScan)
    ->Apply(scenariosAndThreads)->Apply(bench::withWorst)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
