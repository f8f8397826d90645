// 2D vectors of the field frame: metres (positions), m/s (velocities), m/s² (accelerations).
//
// The field frame F has its origin at the field centre, x along the length and y along the width
// (ARCHITECTURE.md). A Vec2 carries no frame itself: names say it (p_FB is the ball's position in F).
#pragma once

#include <Eigen/Core>

namespace ssl {

using Vec2 = Eigen::Vector2d;

/// The unit vector of `v`, or zero when `v` is (numerically) zero.
inline Vec2 unitOrZero(const Vec2& v) {
  const double norm = v.norm();
  return norm > 1e-12 ? Vec2(v / norm) : Vec2::Zero();
}

}  // namespace ssl
