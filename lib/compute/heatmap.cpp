#include "ssltool/compute/heatmap.hpp"

#include <chrono>
#include <stdexcept>

#include <fmt/format.h>

#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/core/parallel_for.hpp"
#ifdef SSL_HAVE_CUDA
#include "ssltool/compute/cuda_backend.hpp"
#endif

namespace ssl {

void validateHeatmapRequest(const HeatmapRequest& request, const FieldGeometry& field) {
  if (!allFinite(request.ball_pos) || !isInsideBoundary(field, request.ball_pos)) {
    throw InputError(fmt::format("--ball-pos: {},{} is outside the field and its boundary", request.ball_pos.x(),
                                 request.ball_pos.y()));
  }
  checkSpeed(request.ball_vel, "", "--ball-vel");
  checkSpeed(request.robot_vel, "", "--robot-vel");
}

HeatmapResult computeHeatmap(const PredictParams& params, const HeatmapRequest& request, Backend backend, int threads,
                             const ProgressFn& progress) {
  const PredictParams predict_params = params;  // a Params' prediction part, by value
  HeatmapResult result;
  result.backend = backend;
  if (backend == Backend::kCuda) {
#ifdef SSL_HAVE_CUDA
    result.threads = static_cast<int>(request.grid.cells());
    result.time = evaluateHeatmapCuda(predict_params, request, &result.compute_seconds);
    if (progress) progress(1.0);
    return result;
#else
    throw std::runtime_error("this build has no CUDA backend (no nvcc at build time); use the omp backend");
#endif
  }
  result.threads = backend == Backend::kSerial ? 1 : parallelThreads(threads);
  const auto start = std::chrono::steady_clock::now();
  // Each row's copy of the cell function carries the warm start along its row (evaluateGrid).
  result.time = evaluateGrid(
      request.grid, backend, result.threads,
      [&predict_params, &request, hint = PursuitHint{}](const Vec2& robot_pos) mutable {
        return heatmapCell(predict_params, request, robot_pos, &hint);
      },
      progress);
  result.compute_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ssl
