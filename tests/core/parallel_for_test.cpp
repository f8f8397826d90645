#include "ssltool/core/parallel_for.hpp"

#include <omp.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace ssl {

TEST_CASE("parallelThreads: a positive count is itself, 0 or less is all threads", "[core][parallel_for]") {
  CHECK(parallelThreads(1) == 1);
  CHECK(parallelThreads(3) == 3);
  CHECK(parallelThreads(0) == omp_get_max_threads());
  CHECK(parallelThreads(-2) == omp_get_max_threads());
}

TEST_CASE("parallelFor calls the body once for every index, on the threads asked for", "[core][parallel_for]") {
  for (const int threads : {0, 1, 2, 3, 8}) {
    for (const std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      CAPTURE(threads, count);
      std::vector<std::atomic<int>> calls(count);
      std::vector<int> team(count, 0);
      parallelFor<16>(count, threads, [&](std::size_t i) {
        calls[i].fetch_add(1);
        team[i] = omp_get_num_threads();
      });
      for (std::size_t i = 0; i < count; ++i) {
        CHECK(calls[i].load() == 1);
        CHECK(team[i] == parallelThreads(threads));
      }
    }
  }
}

TEST_CASE("parallelFor gives the serial loop's results on every thread count and chunk", "[core][parallel_for]") {
  constexpr std::size_t kCount = 777;
  std::vector<double> serial(kCount);
  for (std::size_t i = 0; i < kCount; ++i) serial[i] = static_cast<double>(i * i) / 3.0;
  for (const int threads : {1, 2, 5}) {
    CAPTURE(threads);
    std::vector<double> a(kCount), b(kCount);
    parallelFor<1>(kCount, threads, [&](std::size_t i) { a[i] = static_cast<double>(i * i) / 3.0; });
    parallelFor<64>(kCount, threads, [&](std::size_t i) { b[i] = static_cast<double>(i * i) / 3.0; });
    CHECK(a == serial);
    CHECK(b == serial);
  }
}

TEST_CASE("parallelFor rethrows the exception of the lowest index that threw, after the loop", "[core][parallel_for]") {
  for (const int threads : {1, 2, 4}) {
    CAPTURE(threads);
    // Indices 300, 40 and 41 throw; a serial loop would throw at 40 first, whichever thread got it.
    std::vector<std::atomic<int>> calls(500);
    const auto body = [&](std::size_t i) {
      calls[i].fetch_add(1);
      if (i == 300 || i == 40 || i == 41) throw std::invalid_argument("index " + std::to_string(i));
    };
    CHECK_THROWS_WITH(parallelFor<4>(calls.size(), threads, body), "index 40");
    // Every index below the first failed one ran, each once; none ran twice.
    for (std::size_t i = 0; i <= 40; ++i) CHECK(calls[i].load() == 1);
    for (std::size_t i = 41; i < calls.size(); ++i) CHECK(calls[i].load() <= 1);
  }
  // The exception's type is kept.
  CHECK_THROWS_AS(parallelFor<1>(3, 2, [](std::size_t i) { if (i == 2) throw std::out_of_range("2"); }),
                  std::out_of_range);
}

}  // namespace ssl
