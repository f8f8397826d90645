// Benchmark of the heatmap engine: the paper's two Fig. 6 maps (201 × 226 cells each at 2 cm), and
// the whole field with its boundary at 1 cm (1321 × 961 = 1,269,481 cells in Division A), per
// backend and thread count.
// Each iteration computes all of its maps; the time is the engine's own (compute_seconds, summed over
// the maps: Google Benchmark's manual time), so building the requests is not in it. Counters:
// grid_cells (of all its maps) and cells/s. The two-thread speed-up is the ratio of the full
// field's times on 1 thread and on 2.
// The CUDA backend runs where a device answers, after an untimed warm-up of both Fig. 6 maps that
// also gives its largest difference from the host's cold cells (max_abs_diff_s [s]); elsewhere it is
// skipped with the reason.
// Usage: build/bench/heatmap_bench [Google Benchmark flags]   (3 repetitions unless told)
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "bench_main.hpp"
#include "ssltool/compute/backends.hpp"
#include "ssltool/compute/heatmap.hpp"
#include "ssltool/params/params.hpp"

namespace ssl {
namespace {

std::vector<HeatmapRequest> fig6Maps() {
  std::vector<HeatmapRequest> maps(2);
  for (std::size_t k = 0; k < 2; ++k) {
    maps[k].grid = makeGrid(-2.0, 2.0, -1.5, 3.0, 0.02, "bench");
    maps[k].ball_vel = {0.0, k == 0 ? 0.5 : 1.5};
  }
  return maps;
}

/// The field with its boundary at `res` [m], the ball at (0, 0) moving (1, 1) m/s.
std::vector<HeatmapRequest> fullField(const FieldGeometry& f, double res) {
  HeatmapRequest full;
  const double hx = 0.5 * f.length + f.boundary_width_goal, hy = 0.5 * f.width + f.boundary_width_touch;
  full.grid = makeGrid(-hx, hx, -hy, hy, res, "bench");
  full.ball_vel = {1.0, 1.0};
  return {full};
}

/// Why CUDA cannot run here, or "" when a device answers.
std::string cudaMissing() {
  const BackendInfo info = backendInfo();
  if (info.cuda_devices > 0) return "";
  return info.cuda_compiled ? "no CUDA device answers (" + info.cuda_status + ")"
                            : "this build has no CUDA backend (no nvcc at build time)";
}

/// The largest |cuda - host| of the maps' times [s], the host's cells cold as the device's are (the
/// CPU backends' warm start moves a time within the fast search's bracket); infinite where one has
/// a time and the other not.
double largestCudaDifference(const Params& params, const std::vector<HeatmapRequest>& maps) {
  double worst = 0;
  for (const HeatmapRequest& m : maps) {
    const std::vector<double> s =
        evaluateGrid(m.grid, Backend::kOmp, 0, [&](const Vec2& p) { return heatmapCell(params, m, p); });
    const std::vector<double> c = computeHeatmap(params, m, Backend::kCuda, 0).time;
    for (std::size_t k = 0; k < s.size(); ++k) {
      if (std::isnan(s[k]) != std::isnan(c[k])) worst = std::numeric_limits<double>::infinity();
      if (!std::isnan(s[k]) && !std::isnan(c[k])) worst = std::max(worst, std::abs(s[k] - c[k]));
    }
  }
  return worst;
}

void timeMaps(benchmark::State& state, const Params& params, const std::vector<HeatmapRequest>& maps, Backend backend,
              int threads) {
  if (backend == Backend::kCuda) {
    if (const std::string missing = cudaMissing(); !missing.empty()) {
      state.SkipWithError(missing.c_str());
      return;
    }
    // Also the warm-up: the first kernel loads the module.
    state.counters["max_abs_diff_s"] = largestCudaDifference(params, fig6Maps());
  }
  double cells = 0;
  for (const HeatmapRequest& m : maps) cells += static_cast<double>(m.grid.cells());
  for (auto _ : state) {
    double seconds = 0;
    for (const HeatmapRequest& m : maps) seconds += computeHeatmap(params, m, backend, threads).compute_seconds;
    state.SetIterationTime(seconds);
  }
  state.counters["grid_cells"] = cells;
  state.counters["cells"] = benchmark::Counter(cells, benchmark::Counter::kIsIterationInvariantRate);
}

/// Args: threads (serial and omp; CUDA takes none).
void BM_HeatmapFig6(benchmark::State& state, Backend backend) {
  timeMaps(state, Params::defaults(), fig6Maps(), backend, backend == Backend::kCuda ? 0 : static_cast<int>(state.range(0)));
}

/// Args: the resolution [mm], threads (omp; CUDA takes the resolution alone).
void BM_HeatmapFullField(benchmark::State& state, Backend backend) {
  const Params params = Params::defaults();
  timeMaps(state, params, fullField(params.field, 1e-3 * static_cast<double>(state.range(0))), backend,
           backend == Backend::kCuda ? 0 : static_cast<int>(state.range(1)));
}

void allThreads(benchmark::internal::Benchmark* b) { b->Arg(bench::threadCounts().back())->ArgName("threads"); }

void centimetreOnThreads(benchmark::internal::Benchmark* b) {
  for (int threads : bench::threadCounts()) b->Args({10, threads});
  b->ArgNames({"res_mm", "threads"});
}

void timed(benchmark::internal::Benchmark* b) {
  bench::withWorst(b);
  b->UseManualTime()->Unit(benchmark::kMillisecond);
}

BENCHMARK_CAPTURE(BM_HeatmapFig6, serial, Backend::kSerial)->Arg(1)->ArgName("threads")->Apply(timed);
BENCHMARK_CAPTURE(BM_HeatmapFig6, omp, Backend::kOmp)->Apply(allThreads)->Apply(timed);
BENCHMARK_CAPTURE(BM_HeatmapFig6, cuda, Backend::kCuda)->Apply(timed);
BENCHMARK_CAPTURE(BM_HeatmapFullField, omp, Backend::kOmp)->Apply(centimetreOnThreads)->Apply(timed);
BENCHMARK_CAPTURE(BM_HeatmapFullField, cuda, Backend::kCuda)->Arg(10)->ArgName("res_mm")->Apply(timed);

}  // namespace
}  // namespace ssl

int main(int argc, char** argv) { return ssl::bench::run(argc, argv, 3); }
