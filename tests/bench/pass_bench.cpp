// Benchmark of the pass, shot and dribble point fields (issue #18, point 5): the 10 cm field of the
// playing area (120 × 90 = 10,800 cells in Division A) of an 11 v 11 state, per function, backend
// and thread count, and the real-time direct pass / shot check.
// A field's iteration is the whole per-frame work: the frame (the context and the opponent time
// field, on the same threads) and the grid; counters: frame_ms and field_ms [ms] apart, cells/s.
// The direct check's iteration is one call (µs in the console). The CUDA backend runs the pass field
// at 2 cm (0.27 M cells) where a device answers (after an untimed warm-up), with the OpenMP time of
// the same map beside it (omp_ms) and the largest score difference (max_abs_diff); elsewhere it is
// skipped with the reason.
// Usage: build/bench/pass_bench [Google Benchmark flags]   (5 repetitions unless told)
#include <chrono>
#include <cmath>
#include <string>

#include "bench_main.hpp"
#include "pass/pass_support.hpp"
#include "ssltool/compute/backends.hpp"
#include "ssltool/compute/pass_field.hpp"
#include "ssltool/pass/direct_kick.hpp"

namespace ssl {
namespace {

PassContext benchContext() {
  return makePassContext(test::defaultPassSetup(), test::elevenVersusEleven(), 6, "bench: ");
}

GridSpec playingArea(double res) {
  const FieldGeometry f = test::defaultPassSetup().field;
  const double hx = 0.5 * f.length - 0.5 * res, hy = 0.5 * f.width - 0.5 * res;
  return makeGrid(-hx, hx, -hy, hy, res, "bench");
}

void BM_PassField(benchmark::State& state) {
  const auto function = static_cast<PassFunction>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const PassContext context = benchContext();
  const GridSpec grid = playingArea(0.1);
  double frame_s = 0, field_s = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const PassFrame frame = makePassFrame(context, threads);
    const auto built = std::chrono::steady_clock::now();
    const PassFieldResult r =
        computePassField(frame, function, grid, threads == 1 ? Backend::kSerial : Backend::kOmp, threads);
    const auto done = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.cells.data());
    frame_s += std::chrono::duration<double>(built - start).count();
    field_s += std::chrono::duration<double>(done - built).count();
    state.SetIterationTime(std::chrono::duration<double>(done - start).count());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["frame_ms"] = 1e3 * frame_s / n;
  state.counters["field_ms"] = 1e3 * field_s / n;
  state.counters["cells"] = benchmark::Counter(static_cast<double>(grid.cells()) * n, benchmark::Counter::kIsRate);
  state.SetLabel(std::string(toString(function)));
}

void BM_DirectKick(benchmark::State& state) {
  const PassFrame frame = makePassFrame(benchContext(), 1);
  double heading = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checkDirectKick(frame, heading, 4.0));
    heading += 0.01;
  }
}

void BM_PassFieldCuda2cm(benchmark::State& state) {
  const BackendInfo info = backendInfo();
  if (info.cuda_devices == 0) {
    state.SkipWithError(("no CUDA device: " + info.cuda_status).c_str());
    return;
  }
  const PassFrame frame = makePassFrame(benchContext(), 0);
  const GridSpec grid = playingArea(0.02);
  const PassFieldResult warm = computePassField(frame, PassFunction::kPass, grid, Backend::kCuda, 0);
  const PassFieldResult cpu = computePassField(frame, PassFunction::kPass, grid, Backend::kOmp, 0);
  double worst = 0;
  for (std::size_t k = 0; k < cpu.cells.size(); ++k) worst = std::max(worst, std::abs(cpu.cells[k].score - warm.cells[k].score));
  for (auto _ : state) {
    const PassFieldResult r = computePassField(frame, PassFunction::kPass, grid, Backend::kCuda, 0);
    state.SetIterationTime(r.compute_seconds);
  }
  state.counters["omp_ms"] = 1e3 * cpu.compute_seconds;
  state.counters["max_abs_diff"] = worst;
  state.counters["cells"] = static_cast<double>(grid.cells());
}

void fieldArgs(benchmark::internal::Benchmark* b) {
  for (int f : {0, 1, 2}) {
    for (int t : bench::threadCounts()) b->Args({f, t});
  }
}

BENCHMARK(BM_PassField)->Apply(fieldArgs)->UseManualTime()->Unit(benchmark::kMillisecond)->Apply(bench::withWorst);
BENCHMARK(BM_DirectKick)->Unit(benchmark::kMicrosecond)->Apply(bench::withWorst);
BENCHMARK(BM_PassFieldCuda2cm)->UseManualTime()->Unit(benchmark::kMillisecond)->Apply(bench::withWorst);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 5); }
