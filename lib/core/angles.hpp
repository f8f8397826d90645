// Planar angles (rad): wrapping to (−π, π] and circular statistics.
//
// Yaw angles of robots, IMU offsets and the detour angle of the pursuit are all planar angles; this
// header is the one place that knows how to wrap and average them. Not handled: angles on a sphere.
#pragma once

#include <span>

namespace ssl {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;  ///< one degree [rad]: a value in degrees times kDeg is in radians

/// `angle_rad` wrapped to (−π, π]. Exact for inputs already in range; -π maps to +π.
/// @pre angle_rad is finite.
double wrapAngle(double angle_rad);

/// The signed smallest rotation from `from_rad` to `to_rad`, in (−π, π].
double angleDifference(double to_rad, double from_rad);

/// Circular mean of `angles_rad` (the angle of the mean unit vector), wrapped to (−π, π].
/// @throws std::invalid_argument when `angles_rad` is empty or its unit vectors cancel out
///         (mean resultant length below 1e-12), so no direction is defined.
double circularMean(std::span<const double> angles_rad);

/// Mean resultant length R ∈ [0, 1] of `angles_rad`: 1 when all agree, near 0 when spread out.
/// @throws std::invalid_argument when `angles_rad` is empty.
double meanResultantLength(std::span<const double> angles_rad);

}  // namespace ssl
