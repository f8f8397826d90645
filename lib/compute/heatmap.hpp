// Pursuit-time heatmaps (the paper's Fig. 6): the predicted time to get the ball from every cell.
//
// For each cell centre as the robot's start position, with the given ball start state and robot
// start velocity, the time of predict (lib/predict/pursuit.hpp, fast search) in the chosen mode.
// Cells outside the field and its boundary, and cells where the robot would overlap the ball at
// the start (closer than robot radius + ball radius), get no time (NaN). Units: m, s, field frame.
//
// heatmapCell is the one cell function of every backend: SSL_HD, so the serial and OpenMP
// backends call it on the host and the CUDA backend (compute/cuda_heatmap.cu) runs it, compiled by
// nvcc, in one device thread per cell. The CPU backends warm-start each cell's pursuit search from
// the previous cell of its row (each row starts cold: serial and OpenMP agree bit for bit); the
// CUDA backend computes every cell cold. Both are the cold time within kFastTimeTolerance_s.
#pragma once

#include <limits>
#include <vector>

#include "ssltool/compute/grid.hpp"
#include "ssltool/core/host_device.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl {

struct HeatmapRequest {
  GridSpec grid;
  Vec2 ball_pos = Vec2::Zero();   ///< [m]
  Vec2 ball_vel = Vec2::Zero();   ///< [m/s]
  Vec2 robot_vel = Vec2::Zero();  ///< the robot's start velocity in every cell [m/s]
  PredictMode mode = PredictMode::kPursuit;
};

struct HeatmapResult {
  std::vector<double> time;     ///< [s] per cell, values[j·nx + i]; NaN where no time
  double compute_seconds = 0;   ///< the grid evaluation alone [s] (CUDA: with the copies to and from
                                ///< the device, without starting the CUDA runtime)
  Backend backend = Backend::kOmp;
  int threads = 1;              ///< threads used: 1 for serial, the OpenMP team for omp, one device
                                ///< thread per cell for cuda
};

/// Whether the cell with the robot starting at `robot_pos` gets a time: inside the field and its
/// boundary, and not overlapping the ball.
SSL_HD inline bool heatmapCellHasTime(const PredictParams& params, const HeatmapRequest& request,
                                      const Vec2& robot_pos) {
  return isInsideBoundary(params.field, robot_pos) &&
         !((robot_pos - request.ball_pos).norm() < params.field.robot_radius + params.field.ball_radius);
}

/// The prediction problem of the cell with the robot starting at `robot_pos`.
SSL_HD inline PursuitScenario heatmapScenario(const HeatmapRequest& request, const Vec2& robot_pos) {
  PursuitScenario sc;
  sc.ball_pos = request.ball_pos;
  sc.ball_vel = request.ball_vel;
  sc.robot_pos = robot_pos;
  sc.robot_vel = request.robot_vel;
  return sc;
}

/// The predicted time with the robot starting at `robot_pos`; NaN for the cells without a time.
/// `hint` (may be null): the pursuit search's warm start from the previous cell of the row (see
/// PursuitHint, predict/pursuit.hpp), cleared at a cell without a time; the answer is then the
/// cold one's (the same first accepted grid point, the crossing within kFastTimeTolerance_s).
SSL_HD inline double heatmapCell(const PredictParams& params, const HeatmapRequest& request, const Vec2& robot_pos,
                                 PursuitHint* hint = nullptr) {
  if (!heatmapCellHasTime(params, request, robot_pos)) {
    if (hint != nullptr) hint->clear();
    return std::numeric_limits<double>::quiet_NaN();
  }
  return predict(params, heatmapScenario(request, robot_pos), request.mode, SearchMethod::kFast, hint).time;
}

/// Refuses a request that predict could not take: a ball outside the field and its boundary, or a
/// ball or robot velocity that is not finite or faster than kMaxSpeed_mps (core/bounds.hpp). The
/// grid's own bounds are makeGrid's. Messages name the options: "--ball-vel: 1e+200,0 m/s is faster
/// than 20 m/s (docs/bounds.md)". @throws InputError.
void validateHeatmapRequest(const HeatmapRequest& request, const FieldGeometry& field);

/// Evaluates every cell on `backend` (`threads` 0 = all; ignored by kCuda, which runs one device
/// thread per cell).
/// @pre validateHeatmapRequest(request) passes.
/// @throws std::runtime_error for kCuda when this build has no CUDA backend, or with the CUDA
///         runtime's error when the device fails (no device, out of memory, a failed kernel).
HeatmapResult computeHeatmap(const PredictParams& params, const HeatmapRequest& request, Backend backend, int threads,
                             const ProgressFn& progress = {});

}  // namespace ssl
