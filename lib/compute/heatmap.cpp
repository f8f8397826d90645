#include "compute/heatmap.hpp"

#include <chrono>
#include <limits>
#include <stdexcept>

namespace ssl {

double heatmapCell(const Params& params, const HeatmapRequest& request, const Vec2& robot_pos) {
  if (!isInsideBoundary(params.field, robot_pos) ||
      (robot_pos - request.ball_pos).norm() < params.field.robot_radius + params.field.ball_radius) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  PursuitScenario sc;
  sc.ball_pos = request.ball_pos;
  sc.ball_vel = request.ball_vel;
  sc.robot_pos = robot_pos;
  sc.robot_vel = request.robot_vel;
  return predict(params, sc, request.mode, SearchMethod::kFast).time;
}

HeatmapResult computeHeatmap(const Params& params, const HeatmapRequest& request, Backend backend, int threads,
                             const ProgressFn& progress) {
  if (backend == Backend::kCuda) {
    throw std::runtime_error("the CUDA backend's pursuit kernel has not landed yet (issue #4); use --backend omp");
  }
  HeatmapResult result;
  result.backend = backend;
  result.threads = backend == Backend::kSerial ? 1 : (threads > 0 ? threads : omp_get_max_threads());
  const auto start = std::chrono::steady_clock::now();
  result.time = evaluateGrid(
      request.grid, backend, result.threads,
      [&](const Vec2& robot_pos) { return heatmapCell(params, request, robot_pos); }, progress);
  result.compute_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ssl
