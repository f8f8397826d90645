// Benchmark of ssltool predict: predictions per second of the scan and the fast search, on one
// thread and on all, over 100,000 random scenarios (Division A, ball up to 5 m/s, robot up to 2 m/s).
// Prints mean, spread and worst of 5 repetitions, the evaluations of T(t) per prediction, and how
// often the two methods disagree by more than Δt + t_thres.
// Usage: build/bench/predict_bench [scenarios=100000] [repetitions=5]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "ssltool/predict/pursuit.hpp"
#include "ssltool/params/params.hpp"
#include "support/random_scenarios.hpp"
#include "bench_stats.hpp"

namespace {

using namespace ssl;

using bench::Stats;

Stats stats(const std::vector<double>& rates) { return bench::summarize(rates, bench::Worst::kSmallest); }

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 100000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  const Params params = Params::defaults();
  const std::vector<PursuitScenario> scenarios = test::randomScenarios(n, 42);
  const int all = omp_get_max_threads();
  std::printf("predict benchmark: %zu random scenarios, pursuit mode, dt = %.3f s, t_thres = %.3f s, %d repetitions\n",
              n, params.pursuit.dt, params.pursuit.t_thres, reps);
  std::printf("%-6s %8s %22s %14s %14s %12s\n", "method", "threads", "predictions/s (mean)", "stddev", "worst",
              "evals/pred");
  double fast_all = 0, scan_all = 0, fast_one = 0, scan_one = 0;
  std::vector<PursuitResult> fast_results, scan_results;
  for (SearchMethod method : {SearchMethod::kFast, SearchMethod::kScan}) {
    for (int threads : {1, all}) {
      std::vector<double> rates;
      std::vector<PursuitResult> results;
      for (int r = 0; r < reps; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        results = predictBatch(params, scenarios, PredictMode::kPursuit, method, threads);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rates.push_back(static_cast<double>(n) / s);
      }
      long evals = 0;
      for (const PursuitResult& res : results) evals += res.iterations;
      const Stats st = stats(rates);
      std::printf("%-6s %8d %22.0f %14.0f %14.0f %12.1f\n", toString(method).data(), threads, st.mean, st.stddev,
                  st.worst, static_cast<double>(evals) / static_cast<double>(n));
      double& slot = method == SearchMethod::kFast ? (threads == 1 ? fast_one : fast_all) : (threads == 1 ? scan_one : scan_all);
      slot = st.mean;
      (method == SearchMethod::kFast ? fast_results : scan_results) = results;
      if (all == 1) break;
    }
  }
  std::size_t disagree = 0;
  const double tol = params.pursuit.dt + params.pursuit.t_thres;
  for (std::size_t i = 0; i < n; ++i) disagree += std::abs(fast_results[i].time - scan_results[i].time) > tol;
  std::printf("fast / scan: %.1fx on 1 thread, %.1fx on %d threads\n", fast_one / scan_one,
              (all > 1 ? fast_all / scan_all : fast_one / scan_one), all);
  std::printf("disagreements beyond dt + t_thres: %zu of %zu (%.3f%%)\n", disagree, n,
              100.0 * static_cast<double>(disagree) / static_cast<double>(n));
  return 0;
}
