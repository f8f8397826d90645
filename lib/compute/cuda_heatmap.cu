// The heatmap's CUDA backend: one device thread per cell, each running heatmapCell, the same
// SSL_HD function (and through it the same pursuit, robot motion and ball model source) that the
// serial and OpenMP backends run on the host. Built only when CMake finds nvcc.
#include <cuda_runtime.h>

#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "ssltool/compute/cuda_backend.hpp"
#include "ssltool/compute/heatmap.hpp"

namespace ssl {
namespace {

// The kernel takes the request by value; host (g++ and nvcc's host pass) and device must lay out
// its Eigen vectors alike. Checked in both of nvcc's passes.
static_assert(sizeof(Vec2) == 16 && alignof(Vec2) == 16, "Vec2 layout differs between host and device");
static_assert(std::is_trivially_copyable_v<PredictParams>);

constexpr unsigned kThreadsPerBlock = 128;

__global__ void heatmapKernel(PredictParams params, HeatmapRequest request, double* values) {
  const std::size_t k = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (k >= request.grid.cells()) return;
  const std::size_t i = k % request.grid.nx;
  const std::size_t j = k / request.grid.nx;
  values[k] = heatmapCell(params, request, request.grid.cellCenter(i, j));
}

void check(cudaError_t err, const char* step) {
  if (err == cudaSuccess) return;
  cudaGetLastError();  // clear a non-sticky error for later calls
  throw std::runtime_error(std::string("CUDA backend: ") + step + ": " + cudaGetErrorString(err));
}

// Device memory for the results, freed on every way out.
struct DeviceValues {
  double* ptr = nullptr;
  DeviceValues() = default;
  DeviceValues(const DeviceValues&) = delete;
  DeviceValues& operator=(const DeviceValues&) = delete;
  ~DeviceValues() {
    if (ptr != nullptr) cudaFree(ptr);
  }
};

}  // namespace

std::vector<double> evaluateHeatmapCuda(const PredictParams& params, const HeatmapRequest& request, double* seconds) {
  std::vector<double> values(request.grid.cells());
  // Start the runtime on the current device first (it fails here without a device or driver), so
  // that `seconds` measures the map, not the driver's start.
  check(cudaFree(nullptr), "starting the CUDA runtime");
  const auto start = std::chrono::steady_clock::now();
  if (!values.empty()) {
    const std::size_t bytes = values.size() * sizeof(double);
    DeviceValues device;
    check(cudaMalloc(&device.ptr, bytes), "allocating the results");
    const std::size_t blocks = (values.size() + kThreadsPerBlock - 1) / kThreadsPerBlock;  // ≤ 10^8 / 128
    heatmapKernel<<<static_cast<unsigned>(blocks), kThreadsPerBlock>>>(params, request, device.ptr);
    check(cudaGetLastError(), "launching the kernel");
    check(cudaDeviceSynchronize(), "running the kernel");
    check(cudaMemcpy(values.data(), device.ptr, bytes, cudaMemcpyDeviceToHost), "copying the results back");
  }
  if (seconds != nullptr) {
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return values;
}

}  // namespace ssl
