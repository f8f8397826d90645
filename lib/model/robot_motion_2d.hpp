// Time-optimal-in-family 2D robot motion: two 1D bang-bang axes synchronised by splitting the limits.
//
// The limits are split between the field axes by an angle α ∈ [0, π/2]: x gets (v_max·cos α,
// a_max·cos α), y gets (v_max·sin α, a_max·sin α), so the combined velocity and acceleration stay
// within the circles |v| ≤ v_max and |a| ≤ a_max. α is found by bisection so that both axes arrive
// together (Purwin & D'Andrea 2006; TIGERs' BangBangTrajectory2D and RoboTeam Twente bisect α the
// same way, ssl-facts.md §3). α is restricted to the range where each axis can still reach its
// component of the target velocity (cos α ≥ |vt_x|/v_max, sin α ≥ |vt_y|/v_max).
//
// An axis that starts faster than its split speed limit brakes at its split a_max while the other
// axis may speed up, which can leave the circle |v| ≤ v_max even from a start inside it. For such a
// start, a split that leaves the circle is replaced by the fastest one found that stays inside: the
// first on the way to the α range where no axis starts over its limit, or, where that range is
// empty, the best of a scan of α and the edges of its inside stretches. A start outside the circle
// cannot stay inside; each axis then first brakes to its split limit (planMotion1D).
//
// Where no α makes the axes meet exactly — α pinned at an end of its range by a target velocity
// component, an axis that needs no motion at all, or a jump in one axis's time as α varies — the
// bisection ends at the α where the slower axis is fastest and `time` is the slower axis's time.
// The early axis is then stretched to that time (planMotion1DTimed: ramp at its split a_max to a
// slower cruise velocity), within its split limits. An axis moving fast close to its target cannot
// always take longer (its arrival times have a gap: it must turn and come back); then `time` is
// the first later time at which both axes fit, and both are stretched to it. Where nothing fits
// within 26 s more, `synchronized` is false and the early axis, having arrived, moves on with its
// target velocity component (holding its target when that component is zero).
// Units: m, s, m/s, m/s², in the field frame F. Not modelled: obstacles, rotation, jerk.
// planMotion2D and the arrival times are SSL_HD (host and CUDA device), defined once in
// model/robot_motion_2d_impl.hpp; sampling a Profile2D (positionAt...) is host-only.
#pragma once

#include "core/host_device.hpp"
#include "core/params.hpp"
#include "core/vec2.hpp"
#include "model/robot_motion_1d.hpp"

namespace ssl {

struct Profile2D {
  Profile1D x;
  Profile1D y;
  double alpha = 0;           ///< split angle [rad], in [0, π/2]
  double time = 0;            ///< arrival time [s], max of the axes' times; ∞ when unreachable
  bool synchronized = true;   ///< both axes arrive within kSyncTolerance_s of each other
  bool reachable = true;      ///< false when |v_target| > v_max
};

/// How close the two axes' arrival times must be for `synchronized` [s].
inline constexpr double kSyncTolerance_s = 1e-5;

/// The synchronised profile from (p0, v0) to (p_target, v_target) under `robot`'s limits.
/// @pre all inputs finite; robot params validated. |v_target| > v_max gives reachable = false.
SSL_HD inline Profile2D planMotion2D(const Vec2& p0_F, const Vec2& v0_F, const Vec2& p_target_F,
                                     const Vec2& v_target_F, const RobotParams& robot);

/// The paper's predictRobotArrivalTime(P_r, v_r, P_k, v_k) [s]: planMotion2D(...).time.
SSL_HD inline double predictRobotArrivalTime(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                             const Vec2& v_target_F, const RobotParams& robot);

/// A cheap lower bound on predictRobotArrivalTime [s]: the slower axis alone with the full limits
/// (two 1D times, no search). @pre as predictRobotArrivalTime, and |v_robot| ≤ v_max.
SSL_HD inline double robotArrivalTimeLowerBound(const Vec2& p_robot_F, const Vec2& v_robot_F, const Vec2& p_target_F,
                                                const Vec2& v_target_F, const RobotParams& robot);

Vec2 positionAt(const Profile2D& profile, double t);
Vec2 velocityAt(const Profile2D& profile, double t);
Vec2 accelerationAt(const Profile2D& profile, double t);

}  // namespace ssl

#include "model/robot_motion_2d_impl.hpp"
