// Benchmark of the heatmap engine: the paper's two Fig. 6 maps, and the whole field with its
// boundary at 1 cm (about 1.27 million cells in Division A), per backend and thread count.
// Prints seconds (mean, stddev, worst of the repetitions) and the two-thread speed-up; the CUDA
// backend too where a device answers (after one untimed warm-up map), with its largest difference
// from the serial times, else why it was skipped.
// Usage: build/bench/heatmap_bench [repetitions=3] [full-field resolution, m = 0.01]
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "ssltool/compute/backends.hpp"
#include "ssltool/compute/heatmap.hpp"
#include "ssltool/params/params.hpp"
#include "bench_stats.hpp"

namespace {

using namespace ssl;

using bench::Stats;

Stats stats(const std::vector<double>& seconds) { return bench::summarize(seconds, bench::Worst::kLargest); }

Stats timeMaps(const Params& params, const std::vector<HeatmapRequest>& maps, Backend backend, int threads, int reps) {
  std::vector<double> seconds;
  for (int r = 0; r < reps; ++r) {
    double total = 0;
    for (const HeatmapRequest& m : maps) total += computeHeatmap(params, m, backend, threads).compute_seconds;
    seconds.push_back(total);
  }
  return stats(seconds);
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::atoi(argv[1]) : 3;
  const double full_res = argc > 2 ? std::atof(argv[2]) : 0.01;
  const Params params = Params::defaults();
  const int all = omp_get_max_threads();
  const BackendInfo info = backendInfo();
  const bool cuda = info.cuda_devices > 0;

  std::vector<HeatmapRequest> paper(2);
  for (int k = 0; k < 2; ++k) {
    paper[k].grid = makeGrid(-2.0, 2.0, -1.5, 3.0, 0.02, "bench");
    paper[k].ball_vel = {0.0, k == 0 ? 0.5 : 1.5};
  }
  HeatmapRequest full;
  const FieldGeometry& f = params.field;
  const double hx = 0.5 * f.length + f.boundary_width_goal, hy = 0.5 * f.width + f.boundary_width_touch;
  full.grid = makeGrid(-hx, hx, -hy, hy, full_res, "bench");
  full.ball_vel = {1.0, 1.0};

  std::printf("heatmap benchmark (pursuit, fast search), %d repetitions; seconds: mean / stddev / worst\n", reps);
  std::printf("paper's two Fig. 6 maps, %zu x %zu cells each at 0.02 m:\n", paper[0].grid.nx, paper[0].grid.ny);
  const Stats p_serial = timeMaps(params, paper, Backend::kSerial, 1, reps);
  const Stats p_omp = timeMaps(params, paper, Backend::kOmp, all, reps);
  std::printf("  serial        %8.3f %8.3f %8.3f\n", p_serial.mean, p_serial.stddev, p_serial.worst);
  std::printf("  omp %d thread%s %8.3f %8.3f %8.3f\n", all, all == 1 ? " " : "s", p_omp.mean, p_omp.stddev, p_omp.worst);
  if (cuda) {
    double worst_diff = 0;
    for (const HeatmapRequest& m : paper) {  // also the warm-up: the first kernel loads the module
      const std::vector<double> s = computeHeatmap(params, m, Backend::kSerial, 1).time;
      const std::vector<double> c = computeHeatmap(params, m, Backend::kCuda, 0).time;
      for (std::size_t k = 0; k < s.size(); ++k) {
        if (std::isnan(s[k]) != std::isnan(c[k])) worst_diff = std::numeric_limits<double>::infinity();
        if (!std::isnan(s[k]) && !std::isnan(c[k])) worst_diff = std::max(worst_diff, std::abs(s[k] - c[k]));
      }
    }
    const Stats p_cuda = timeMaps(params, paper, Backend::kCuda, 0, reps);
    std::printf("  cuda          %8.3f %8.3f %8.3f   (largest |cuda - serial| %.3g s)\n", p_cuda.mean, p_cuda.stddev,
                p_cuda.worst, worst_diff);
  }
  std::printf("full field with boundary, %zu x %zu = %zu cells at %.3f m, ball at (0, 0) moving (1, 1) m/s:\n",
              full.grid.nx, full.grid.ny, full.grid.cells(), full_res);
  const std::vector<HeatmapRequest> one = {full};
  const Stats f_one = timeMaps(params, one, Backend::kOmp, 1, reps);
  std::printf("  omp 1 thread  %8.3f %8.3f %8.3f\n", f_one.mean, f_one.stddev, f_one.worst);
  if (all > 1) {
    const Stats f_all = timeMaps(params, one, Backend::kOmp, all, reps);
    std::printf("  omp %d threads %8.3f %8.3f %8.3f\n", all, f_all.mean, f_all.stddev, f_all.worst);
    std::printf("  speed-up %d threads / 1: %.2fx\n", all, f_one.mean / f_all.mean);
  }
  if (cuda) {
    const Stats f_cuda = timeMaps(params, one, Backend::kCuda, 0, reps);
    std::printf("  cuda          %8.3f %8.3f %8.3f\n", f_cuda.mean, f_cuda.stddev, f_cuda.worst);
  } else {
    std::printf("cuda: skipped, %s\n",
                info.cuda_compiled ? ("no CUDA device answers (" + info.cuda_status + ")").c_str()
                                   : "this build has no CUDA backend (no nvcc at build time)");
  }
  return 0;
}
