// SSL_HD: a function compiled for the host and, under nvcc, for a CUDA device as well.
//
// The algorithms that a CUDA kernel runs (the ball model, the 1D and 2D robot motion, the pursuit
// and the heatmap cell) are written once, in headers, as `SSL_HD inline` functions: g++ compiles
// them for the serial and OpenMP backends, nvcc for the CUDA kernel (compute/cuda_heatmap.cu).
// Without nvcc the macro is empty and they are plain inline C++.
#pragma once

#if defined(__CUDACC__)
#define SSL_HD __host__ __device__
#else
#define SSL_HD
#endif
