// Benchmark of dribbler-sim sweeps: 10,000 runs of 2 s at dt = 1e-4 s (RK4 with event location),
// a 100 × 100 sweep of M and c2 around Table 1, on one thread and on all.
// Prints seconds (mean, stddev, worst of the repetitions) and runs per second.
// Usage: build/bench/dribbler_bench [repetitions=3] [runs per side=100]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "bench_stats.hpp"
#include "ssltool/dribbler/sweep.hpp"

int main(int argc, char** argv) {
  using namespace ssl;
  const int reps = argc > 1 ? std::atoi(argv[1]) : 3;
  const int side = argc > 2 ? std::atoi(argv[2]) : 100;
  DribblerRunOptions options;  // 2 s at 1e-4 s, RK4
  std::vector<SweepAxis> grid = {{"M", {}}, {"c2", {}}};
  for (int i = 0; i < side; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(side - 1);
    grid[0].values.push_back(0.05 + 0.2 * u);
    grid[1].values.push_back(5.0 + 30.0 * u);
  }
  const std::vector<DribblerCase> cases = sweepCases(DribblerModel{}, options, {0.05}, grid);
  std::printf("dribbler benchmark: %zu runs of %.1f s at dt = %g s (RK4), %d repetitions\n", cases.size(),
              options.t_end, options.dt, reps);
  std::printf("%8s %10s %10s %10s %14s\n", "threads", "mean [s]", "stddev", "worst", "runs/s");
  double one = 0;
  for (int threads : {1, omp_get_max_threads()}) {
    std::vector<double> seconds;
    for (int r = 0; r < reps; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::vector<DribblerRun> runs = runDribblerCases(cases, threads);
      seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (runs.empty()) return 1;
    }
    const bench::Stats st = bench::summarize(seconds, bench::Worst::kLargest);
    const double mean = st.mean;
    std::printf("%8d %10.3f %10.3f %10.3f %14.0f\n", threads, st.mean, st.stddev, st.worst,
                static_cast<double>(cases.size()) / st.mean);
    if (threads == 1) one = mean;
    else std::printf("speed-up %d threads / 1: %.2fx\n", threads, one / mean);
    if (omp_get_max_threads() == 1) break;
  }
  return 0;
}
