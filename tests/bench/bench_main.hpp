// What the benchmarks in tests/bench/ share on Google Benchmark: the thread counts they run at, the
// worst case of the repetitions, and main() with the default repetitions.
//
// Every benchmark runs its default number of repetitions, and the console shows their aggregates:
// mean, median, stddev, cv, max and min, of the times and of every counter. The worst case is the
// max of a time and the min of a rate. Flags given on the command line come after the defaults and
// win, e.g. --benchmark_repetitions=1 --benchmark_min_time=0.01 for a quick check, or
// --benchmark_filter=REGEX; --help lists them. A rate counter is named by what it counts, and
// Google Benchmark prints it per second: predictions=182.8k/s.
#pragma once

#include <omp.h>

#include <algorithm>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace ssl::bench {

/// One thread, and all that OpenMP has (the same once on a one-core machine).
inline std::vector<int> threadCounts() {
  const int all = omp_get_max_threads();
  return all == 1 ? std::vector<int>{1} : std::vector<int>{1, all};
}

/// The max and the min of the repetitions as aggregates beside mean, median, stddev and cv; for
/// ->Apply(bench::withWorst).
inline void withWorst(benchmark::internal::Benchmark* b) {
  b->ComputeStatistics("max", [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); })
      ->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

/// Parses the Google Benchmark flags after the defaults, leaving the other arguments in argc/argv.
inline void initialize(int* argc, char** argv, int repetitions) {
  std::vector<std::string> defaults = {"--benchmark_repetitions=" + std::to_string(repetitions),
                                       "--benchmark_display_aggregates_only=true"};
  std::vector<char*> args = {argv[0]};
  for (std::string& d : defaults) args.push_back(d.data());
  args.insert(args.end(), argv + 1, argv + *argc);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  *argc = n;
  std::copy(args.begin(), args.begin() + n, argv);  // the arguments Google Benchmark left, fewer than before
}

/// Runs the registered benchmarks; 1 when an argument is not a Google Benchmark flag.
inline int run(int argc, char** argv, int repetitions) {
  initialize(&argc, argv, repetitions);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace ssl::bench
