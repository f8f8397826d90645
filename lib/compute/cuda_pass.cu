// The pass fields' CUDA backend: one device thread per cell, each running passFieldCell, the same
// SSL_HD source (and through it the same ball model and robot bounds) that the serial and OpenMP
// backends run on the host. Built only when CMake finds nvcc.
#include <cuda_runtime.h>

#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "ssltool/compute/cuda_pass.hpp"

namespace ssl {
namespace {

static_assert(sizeof(Vec2) == 16 && alignof(Vec2) == 16, "Vec2 layout differs between host and device");
static_assert(std::is_trivially_copyable_v<PassCellResult>);

constexpr unsigned kThreadsPerBlock = 128;

__global__ void passFieldKernel(PassContext ctx, PassFunction function, GridSpec grid, PassCellResult* cells) {
  const std::size_t k = static_cast<std::size_t>(blockIdx.x) * blockDim.x + threadIdx.x;
  if (k >= grid.cells()) return;
  cells[k] = passFieldCell(function, ctx, grid.cellCenter(k % grid.nx, k / grid.nx));
}

void check(cudaError_t err, const char* step) {
  if (err == cudaSuccess) return;
  cudaGetLastError();
  throw std::runtime_error(std::string("CUDA backend: ") + step + ": " + cudaGetErrorString(err));
}

// Device memory, freed on every way out.
template <class T>
struct DeviceArray {
  T* ptr = nullptr;
  DeviceArray() = default;
  DeviceArray(const DeviceArray&) = delete;
  DeviceArray& operator=(const DeviceArray&) = delete;
  ~DeviceArray() {
    if (ptr != nullptr) cudaFree(ptr);
  }
};

}  // namespace

std::vector<PassCellResult> evaluatePassFieldCuda(const PassFrame& frame, PassFunction function, const GridSpec& grid,
                                                  double* seconds) {
  std::vector<PassCellResult> cells(grid.cells());
  check(cudaFree(nullptr), "starting the CUDA runtime");
  const auto start = std::chrono::steady_clock::now();
  if (!cells.empty()) {
    PassContext ctx = frame.context();
    const std::vector<double>& times = frame.opponentTimes();
    DeviceArray<double> device_times;
    DeviceArray<PassCellResult> device_cells;
    check(cudaMalloc(&device_times.ptr, times.size() * sizeof(double)), "allocating the opponent time field");
    check(cudaMemcpy(device_times.ptr, times.data(), times.size() * sizeof(double), cudaMemcpyHostToDevice),
          "copying the opponent time field");
    ctx.opponent_time.values = device_times.ptr;
    const std::size_t bytes = cells.size() * sizeof(PassCellResult);
    check(cudaMalloc(&device_cells.ptr, bytes), "allocating the results");
    const std::size_t blocks = (cells.size() + kThreadsPerBlock - 1) / kThreadsPerBlock;
    passFieldKernel<<<static_cast<unsigned>(blocks), kThreadsPerBlock>>>(ctx, function, grid, device_cells.ptr);
    check(cudaGetLastError(), "launching the kernel");
    check(cudaDeviceSynchronize(), "running the kernel");
    check(cudaMemcpy(cells.data(), device_cells.ptr, bytes, cudaMemcpyDeviceToHost), "copying the results back");
  }
  if (seconds != nullptr) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return cells;
}

}  // namespace ssl
