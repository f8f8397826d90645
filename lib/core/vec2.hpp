// 2D vectors of the field frame: metres (positions), m/s (velocities), m/s² (accelerations).
//
// The field frame F has its origin at the field centre, x along the length and y along the width
// (ARCHITECTURE.md). A Vec2 carries no frame itself: names say it (p_FB is the ball's position in F).
// Vec2 works in CUDA device code too (Eigen's fixed-size types are EIGEN_DEVICE_FUNC), except for
// a few members that Eigen 3.4.0 marks host-only: use ssl::allFinite(v), not v.allFinite(), in
// SSL_HD code.
#pragma once

#include "ssltool/core/host_device.hpp"

#if defined(__CUDACC__)
// Eigen 3.4.0 marks its defaulted DenseStorage copy and move members __host__ __device__, which
// nvcc ignores with warning 20012 at every inclusion; the annotations do no harm.
#pragma nv_diag_suppress 20012
#endif
#include <Eigen/Core>
#if defined(__CUDACC__)
#pragma nv_diag_default 20012
#endif

#include <cmath>

namespace ssl {

using Vec2 = Eigen::Vector2d;

/// The unit vector of `v`, or zero when `v` is (numerically) zero.
SSL_HD inline Vec2 unitOrZero(const Vec2& v) {
  const double norm = v.norm();
  return norm > 1e-12 ? Vec2(v / norm) : Vec2::Zero();
}

/// Both components finite (Eigen's allFinite(), which is host-only in Eigen 3.4.0).
SSL_HD inline bool allFinite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace ssl
