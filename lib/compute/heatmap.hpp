// Pursuit-time heatmaps (the paper's Fig. 6): the predicted time to get the ball from every cell.
//
// For each cell centre as the robot's start position, with the given ball start state and robot
// start velocity, the time of predict (lib/predict/pursuit.hpp, fast search) in the chosen mode.
// Cells outside the field and its boundary, and cells where the robot would overlap the ball at
// the start (closer than robot radius + ball radius), get no time (NaN). Units: m, s, field frame.
#pragma once

#include <vector>

#include "compute/grid.hpp"
#include "core/params.hpp"
#include "predict/pursuit.hpp"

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
  double compute_seconds = 0;   ///< the grid evaluation alone [s]
  Backend backend = Backend::kOmp;
  int threads = 1;              ///< threads used (1 for serial)
};

/// The predicted time with the robot starting at `robot_pos`; NaN for the cells without a time.
double heatmapCell(const Params& params, const HeatmapRequest& request, const Vec2& robot_pos);

/// Evaluates every cell on `backend` (kSerial or kOmp; `threads` 0 = all).
/// @throws std::runtime_error for kCuda (its kernel has not landed).
HeatmapResult computeHeatmap(const Params& params, const HeatmapRequest& request, Backend backend, int threads,
                             const ProgressFn& progress = {});

}  // namespace ssl
