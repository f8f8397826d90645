// Benchmark of dribbler-sim sweeps: runs of 2 s at dt = 1e-4 s (RK4 with event location), a
// side × side sweep of M and c2 around Table 1 (100 × 100 = 10,000 runs), on one thread and on all.
// Each iteration runs the whole sweep; counter: runs/s. The speed-up is the ratio of the
// times on 1 thread and on 2.
// Usage: build/bench/dribbler_bench [Google Benchmark flags]   (3 repetitions unless told)
#include <vector>

#include "bench_main.hpp"
#include "ssltool/dribbler/sweep.hpp"

namespace ssl {
namespace {

/// Args: runs per side of the sweep, threads.
void BM_DribblerSweep(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  DribblerRunOptions options;  // 2 s at 1e-4 s, RK4
  std::vector<SweepAxis> grid = {{"M", {}}, {"c2", {}}};
  for (int i = 0; i < side; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(side - 1);
    grid[0].values.push_back(0.05 + 0.2 * u);
    grid[1].values.push_back(5.0 + 30.0 * u);
  }
  const std::vector<DribblerCase> cases = sweepCases(DribblerModel{}, options, {0.05}, grid);
  for (auto _ : state) {
    const std::vector<DribblerRun> runs = runDribblerCases(cases, threads);
    benchmark::DoNotOptimize(runs.data());
    if (runs.size() != cases.size()) {
      state.SkipWithError("runDribblerCases lost runs");
      break;
    }
  }
  const auto n = static_cast<double>(cases.size());
  state.counters["runs"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}

void sidesAndThreads(benchmark::internal::Benchmark* b) {
  for (int threads : bench::threadCounts()) b->Args({100, threads});
  b->ArgNames({"side", "threads"});
}

BENCHMARK(BM_DribblerSweep)->Apply(sidesAndThreads)->Apply(bench::withWorst)->UseRealTime()->Unit(benchmark::kSecond);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 3); }
