// The pass, shot and dribble point fields over a grid (issue #18), on the serial, OpenMP or CUDA
// backend: passFieldCell (pass/pass_cells.hpp) at every cell centre of the grid, on one frame's
// context (pass/pass_context.hpp, built once per world state).
//
// The CPU backends run the cells through evaluateGrid (compute/grid.hpp): serial and OpenMP agree bit
// for bit. The CUDA backend (compute/cuda_pass.cu) runs the same SSL_HD cell source, one device thread
// per cell, on the context and a device copy of its opponent time field; built without FMA
// contraction (lib/CMakeLists.txt), its cells match the host's to rounding. Units: m, s, field frame.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "ssltool/compute/grid.hpp"
#include "ssltool/pass/pass_cells.hpp"
#include "ssltool/pass/pass_context.hpp"

namespace ssl {

struct PassFieldResult {
  std::vector<PassCellResult> cells;  ///< cells[j·nx + i]
  double compute_seconds = 0;         ///< the grid evaluation alone [s] (CUDA: with the copies)
  Backend backend = Backend::kOmp;
  int threads = 1;                    ///< 1 for serial, the OpenMP team, or one device thread a cell
};

/// "pass", "shoot", "dribble".
std::string_view toString(PassFunction function);
/// The function of a name above. @throws InputError naming `label` for another name.
PassFunction passFunctionFromString(std::string_view name, std::string_view label);

/// The names of `function`'s parts, in the order of PassCellResult::parts (partCount of them), as the
/// CSV's columns after x,y,score: pass: margin, ball_time, receiver_time, interception_margin,
/// shot_angle, kick_speed, chip, receiver; shoot: open_angle, goal_angle, direction, goal_distance,
/// ball_time; dribble: margin, carrier_time, opponent_time, shot_angle, distance.
std::span<const std::string_view> passPartNames(PassFunction function);

/// Evaluates `function` on every cell of `grid` on `backend` (`threads` 0 = all; ignored by kCuda).
/// @throws std::runtime_error for kCuda when this build has no CUDA backend or the device fails.
PassFieldResult computePassField(const PassFrame& frame, PassFunction function, const GridSpec& grid, Backend backend,
                                 int threads, const ProgressFn& progress = {});

/// The scores of `cells`, in their order (for figures and best points).
std::vector<double> passScores(const std::vector<PassCellResult>& cells);

}  // namespace ssl
