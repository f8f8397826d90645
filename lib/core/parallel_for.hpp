// The library's one batch loop on OpenMP threads: predict's scenario and possession batches, the
// dribbler sweeps and compute's grid rows all run their iterations through parallelFor.
//
// parallelFor<kChunk>(count, threads, body) calls body(i) once for every i in [0, count), on
// parallelThreads(threads) OpenMP threads, handing out kChunk consecutive indices at a time to
// whichever thread is free (schedule(dynamic, kChunk)). Which thread runs an index is not fixed:
// body must write only what index i owns (e.g. results[i]); the results are then the same on every
// thread count. An exception thrown by body does not leave the parallel region (which would
// terminate the program): the loop finishes, skipping the indices after the first failed one, and
// the exception of the lowest failed index, the one a serial loop would throw, is rethrown.
// Not handled here: nested parallelism, a serial path without OpenMP (threads = 1 still runs a team
// of one), cancellation.
#pragma once

#include <omp.h>

#include <atomic>
#include <cstddef>
#include <exception>

namespace ssl {

/// The number of threads for a `threads` argument: itself when positive; 0 (or less) means all,
/// omp_get_max_threads() (OMP_NUM_THREADS, else the core count).
inline int parallelThreads(int threads) { return threads > 0 ? threads : omp_get_max_threads(); }

/// body(i) for i in [0, count) on parallelThreads(threads) threads, kChunk indices at a time.
/// `body` takes a std::size_t and must be safe to call from several threads at once for distinct i.
/// @throws whatever body threw for the lowest index that threw, after the loop.
template <int kChunk, class Body>
void parallelFor(std::size_t count, int threads, Body&& body) {
  static_assert(kChunk > 0, "a chunk holds at least one index");
  const long n = static_cast<long>(count);
  std::atomic<long> first_failed{n};  // the lowest index that threw so far; n: none
  std::exception_ptr error;           // its exception, written under the critical section
#pragma omp parallel for num_threads(parallelThreads(threads)) schedule(dynamic, kChunk)
  for (long i = 0; i < n; ++i) {
    if (i > first_failed.load(std::memory_order_relaxed)) continue;  // cannot change what is thrown
    try {
      body(static_cast<std::size_t>(i));
    } catch (...) {
#pragma omp critical(ssl_parallel_for_error)
      if (i < first_failed.load(std::memory_order_relaxed)) {
        first_failed.store(i, std::memory_order_relaxed);
        error = std::current_exception();
      }
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace ssl
