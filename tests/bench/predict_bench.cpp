// Benchmark of ssltool predict: predictions per second of the scan and the fast search, on one
// thread and on all, over 100,000 random scenarios (Division A, ball up to 5 m/s, robot up to 2 m/s).
// Each iteration predicts the whole batch. Counters: predictions/s, the evaluations of T(t) per
// prediction (evals/pred), and on the scan the scenarios where the two methods disagree by more than
// Δt + t_thres (disagreements, of the batch). fast / scan is the ratio of their predictions/s.
// Usage: build/bench/predict_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <cmath>
#include <cstddef>
#include <vector>

#include "bench_main.hpp"
#include "ssltool/predict/pursuit.hpp"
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

BENCHMARK_CAPTURE(BM_PredictBatch, fast, SearchMethod::kFast)
    ->Apply(scenariosAndThreads)->Apply(bench::withWorst)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PredictBatch, scan, SearchMethod::kScan)
    ->Apply(scenariosAndThreads)->Apply(bench::withWorst)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
