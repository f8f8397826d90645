// The pass fields' CUDA backend: passFieldCell (pass/pass_cells.hpp) in one device thread per cell.
//
// Defined only in builds with CUDA (compute/cuda_pass.cu); computePassField calls it for Backend::kCuda.
#pragma once

#include <vector>

#include "ssltool/compute/grid.hpp"
#include "ssltool/pass/pass_cells.hpp"
#include "ssltool/pass/pass_context.hpp"

namespace ssl {

/// cells[j·nx + i] = passFieldCell(function, frame.context(), grid.cellCenter(i, j)) on the current
/// CUDA device, with the frame's opponent time field copied there. `seconds`, when not null, receives
/// the time from the device allocations to the results back on the host.
/// @throws std::runtime_error naming the step and the CUDA runtime's error on any CUDA failure.
std::vector<PassCellResult> evaluatePassFieldCuda(const PassFrame& frame, PassFunction function, const GridSpec& grid,
                                                  double* seconds = nullptr);

}  // namespace ssl
