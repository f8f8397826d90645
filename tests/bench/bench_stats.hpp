// Mean, spread and worst of a benchmark's repetitions, shared by the benchmarks in tests/bench/.
#pragma once

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace ssl::bench {

struct Stats {
  double mean, stddev, worst;
};

/// Which end is the worst: the largest for times, the smallest for rates.
enum class Worst { kLargest, kSmallest };

/// @pre !values.empty()
inline Stats summarize(const std::vector<double>& values, Worst worst) {
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double var = 0;
  for (double x : values) var += (x - mean) * (x - mean);
  const double w = worst == Worst::kLargest ? *std::max_element(values.begin(), values.end())
                                            : *std::min_element(values.begin(), values.end());
  return {mean, std::sqrt(var / n), w};
}

}  // namespace ssl::bench
