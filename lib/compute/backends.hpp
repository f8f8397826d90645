// Which compute backends this build has: serial always, OpenMP always, CUDA when built with nvcc.
//
// The grid evaluation backends themselves come with the heatmap issue; this header answers the
// questions `ssltool --version` and `--backend auto` ask: what is compiled in, what can run here.
#pragma once

#include <string>

namespace ssl {

struct BackendInfo {
  std::string version;         ///< ssltool's version
  int openmp_version = 0;      ///< _OPENMP date macro, e.g. 201511 (OpenMP 4.5)
  int openmp_max_threads = 0;  ///< omp_get_max_threads() (OMP_NUM_THREADS or the core count)
  bool cuda_compiled = false;  ///< the CUDA backend was built (nvcc was found)
  int cuda_devices = 0;        ///< devices that answer; 0 without a driver or GPU
  std::string cuda_status;     ///< the runtime's word on devices, e.g. "no CUDA-capable device"
};

/// Queries the build and the machine. Never throws: a missing driver is a status, not an error.
BackendInfo backendInfo();

}  // namespace ssl
