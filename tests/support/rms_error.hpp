// The root mean square and the worst of a series of errors, for accuracy tests and benchmarks.
#pragma once

#include <algorithm>
#include <cmath>

namespace ssl::test {

struct RmsError {
  double sum_sq = 0;
  double worst = 0;  ///< the largest |error|
  long n = 0;
  void add(double error) {
    sum_sq += error * error;
    worst = std::max(worst, std::abs(error));
    ++n;
  }
  double rms() const { return n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0; }
};

}  // namespace ssl::test
