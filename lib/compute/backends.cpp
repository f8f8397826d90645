#include "ssltool/compute/backends.hpp"

#include <omp.h>

namespace ssl {

#ifdef SSL_HAVE_CUDA
namespace detail {
int cudaDeviceCount(std::string& status);  // compute/cuda_device.cu
}
#endif

BackendInfo backendInfo() {
  BackendInfo info;
  info.version = SSL_VERSION;
  info.openmp_version = _OPENMP;
  info.openmp_max_threads = omp_get_max_threads();
#ifdef SSL_HAVE_CUDA
  info.cuda_compiled = true;
  info.cuda_devices = detail::cudaDeviceCount(info.cuda_status);
#else
  info.cuda_status = "not compiled (no nvcc at build time)";
#endif
  return info;
}

}  // namespace ssl
