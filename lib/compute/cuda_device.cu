// CUDA device discovery for the CUDA backend; built only when CMake finds nvcc.
#include <cuda_runtime.h>

#include <string>

namespace ssl::detail {

int cudaDeviceCount(std::string& status) {
  int count = 0;
  const cudaError_t err = cudaGetDeviceCount(&count);
  if (err != cudaSuccess) {
    status = cudaGetErrorString(err);
    cudaGetLastError();  // clear the sticky error for later calls
    return 0;
  }
  status = count > 0 ? "ok" : "no device";
  return count;
}

}  // namespace ssl::detail
