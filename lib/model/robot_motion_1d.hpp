// Time-optimal 1D motion of a robot axis under |v| ≤ v_max and |a| ≤ a_max (bang-bang).
//
// From any start (p0, v0) to any target (p_target, v_target) with |v_target| ≤ v_max: accelerate
// towards a peak velocity, cruise there if the peak is capped at ±v_max, then change to v_target,
// all at the one acceleration bound a_max (speeding up and braking alike). This covers the
// triangle and trapezoid shapes, overshoot (the target is passed and approached again from the
// other side) and reversal (the start velocity points away from the target). A start faster than
// v_max first brakes at a_max down to v_max (the only way back within the limits; TIGERs' adaptVel
// clamps instead). Units: m, s, m/s, m/s². Not modelled: jerk limits, separate braking limit.
// The planning functions and positionAt/velocityAt are SSL_HD (host and CUDA device), defined once
// in model/robot_motion_1d_impl.hpp; accelerationAt is host-only (robot_motion_1d.cpp).
#pragma once

#include <array>
#include <cstddef>

#include "ssltool/core/host_device.hpp"

namespace ssl {

struct MotionLimits1D {
  double v_max = 0;  ///< [m/s], ≥ 0
  double a_max = 0;  ///< [m/s²], ≥ 0
};

/// One constant-acceleration piece of a profile, starting at time `t_start`.
struct Segment1D {
  double t_start = 0;   ///< [s]
  double duration = 0;  ///< [s], ≥ 0
  double p_start = 0;   ///< [m]
  double v_start = 0;   ///< [m/s]
  double acc = 0;       ///< [m/s²]
};

enum class Profile1DShape {
  kAtTarget,   ///< already at the target state: time 0
  kTriangle,   ///< peak velocity below v_max: accelerate, then change to v_target
  kTrapezoid,  ///< peak capped at ±v_max: accelerate, cruise, then change to v_target
  kUnreachable ///< |v_target| > v_max, or zero limits with a target away from the start: time = ∞
};

/// A time-optimal 1D profile: at most four segments (over-speed brake, accelerate, cruise, change).
struct Profile1D {
  std::array<Segment1D, 4> segments{};
  std::size_t count = 0;
  double time = 0;             ///< arrival time at the target state [s] (∞ when unreachable)
  Profile1DShape shape = Profile1DShape::kAtTarget;
  bool braked_from_over_speed = false;  ///< the start was faster than v_max
  double peak_velocity = 0;    ///< signed velocity at the end of the accelerating segment [m/s]
  double p_end = 0;            ///< target position [m]
  double v_end = 0;            ///< target velocity [m/s]
};

/// The time-optimal profile from (p0, v0) to (p_target, v_target).
/// @pre all inputs finite, limits ≥ 0. |v_target| > v_max gives kUnreachable (time ∞).
SSL_HD inline Profile1D planMotion1D(double p0, double v0, double p_target, double v_target,
                                     const MotionLimits1D& limits);

/// planMotion1D(...).time without building the segments (for searches that call it often).
SSL_HD inline double motionTime1D(double p0, double v0, double p_target, double v_target,
                                  const MotionLimits1D& limits);

/// A profile from (p0, v0) to (p_target, v_target) that arrives at exactly `duration` ≥ the
/// time-optimal time, for synchronising axes: change at a_max to a cruise velocity v_c, cruise,
/// change at a_max to v_target, with v_c found by bisection (the distance covered grows with v_c).
/// A start at rest on a target at rest holds it (no segments, time = duration), whatever the limits.
/// Returns kUnreachable (time ∞) when no such profile covers the distance in that time, or when
/// |v_target| exceeds v_max; a start over v_max first brakes to it. @pre inputs finite, limits ≥ 0,
/// duration ≥ 0.
SSL_HD inline Profile1D planMotion1DTimed(double p0, double v0, double p_target, double v_target,
                                          const MotionLimits1D& limits, double duration);

/// The earliest duration ≥ `not_before` [s] at which planMotion1DTimed fits. At a duration D the
/// reachable positions (arriving with v_target) form the interval between the profiles that cruise
/// slowest and fastest; its ends are concave and convex in D, so the durations that fit are
/// [τ, g1] ∪ [g2, ∞) with τ = motionTime1D: at most one gap, where an axis moving fast close to its
/// target must turn and come back. The answer is `not_before`, τ or g2, in closed form. ∞ where
/// nothing fits (zero limits away from a target at rest, |v_target| > v_max).
/// @pre inputs finite, limits ≥ 0, not_before ≥ 0.
SSL_HD inline double firstTimedArrival1D(double p0, double v0, double p_target, double v_target,
                                        const MotionLimits1D& limits, double not_before);

/// State of the profile at time `t` [s]: before 0 the start state; after `time` the target
/// position moving on with the target velocity (a zero v_target holds the target).
SSL_HD inline double positionAt(const Profile1D& profile, double t);
SSL_HD inline double velocityAt(const Profile1D& profile, double t);
double accelerationAt(const Profile1D& profile, double t);

}  // namespace ssl

#include "ssltool/model/robot_motion_1d_impl.hpp"
