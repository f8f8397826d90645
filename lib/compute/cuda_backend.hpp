// The heatmap's CUDA backend: heatmapCell (compute/heatmap.hpp) in one device thread per cell.
//
// Defined only in builds with CUDA (compute/cuda_heatmap.cu, compiled when CMake finds nvcc;
// backendInfo().cuda_compiled says so at run time); computeHeatmap calls it for Backend::kCuda.
#pragma once

#include <vector>

#include "ssltool/compute/heatmap.hpp"
#include "ssltool/predict/predict_params.hpp"

namespace ssl {

/// values[j·nx + i] = heatmapCell(params, request, request.grid.cellCenter(i, j)), computed on the
/// current CUDA device. `seconds`, when not null, receives the time from the device allocation to
/// the results back on the host (the CUDA runtime is started before it).
/// @throws std::runtime_error naming the step and the CUDA runtime's error string on any CUDA
///         failure: no device or driver, out of memory, a failed launch or kernel (a failed
///         SSL_DEMAND in device code traps the kernel).
std::vector<double> evaluateHeatmapCuda(const PredictParams& params, const HeatmapRequest& request,
                                        double* seconds = nullptr);

}  // namespace ssl
