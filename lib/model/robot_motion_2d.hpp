// Time-optimal-in-family 2D robot motion: two 1D bang-bang axes synchronised by splitting the limits.
//
// The limits are split between the field axes by an angle α ∈ [0, π/2]: x gets (v_max·cos α,
// a_max·cos α), y gets (v_max·sin α, a_max·sin α), so the combined velocity and acceleration stay
// within the circles |v| ≤ v_max and |a| ≤ a_max. α is found by a root search so that both axes
// arrive together (Purwin & D'Andrea 2006; TIGERs' BangBangTrajectory2D and RoboTeam Twente bisect
// α the same way, ssl-facts.md §3): Brent's method where neither axis starts over its share of
// v_max and the crossing is provably the best split, regula falsi elsewhere (impl.hpp says why).
// α is restricted to the range where each axis can still reach its component of the target
// velocity (cos α ≥ |vt_x|/v_max, sin α ≥ |vt_y|/v_max).
//
// The time is the earliest at which both axes of one split arrive together, each within its share
// of the limits, minimised over the splits. Usually that is where the bisection ends: the axes'
// time-optimal times meet there, and no split's slower axis is faster. Otherwise the early axis
// must wait: stretched to the slower time within its split limits (planMotion1DTimed: ramp to a
// slower cruise velocity), where it can. An axis moving fast close to its target cannot always
// take longer (its arrival times have a gap: it must turn and come back, firstTimedArrival1D), and
// α pinned at an end of its range, an axis that needs no motion or a jump in one axis's time can
// leave the bisection where the axes do not meet. There the common arrival time of each split is
// known in closed form, and a split slower in its slower axis may let both arrive together
// sooner: the nearest split on either side where they can (a root search on how far a split is
// from fitting, in impl.hpp), or where that need not be the best, the best of kScanSplits + 1
// splits (evenly spaced in tan(α/2)), narrowed by golden-section steps. Along a moving target this keeps the time from jumping by seconds where
// stretching at the bisection's split alone did. Where no split fits at all, `synchronized` is false and the early axis, having
// arrived, moves on with its target velocity component (holding its target when that component is
// zero).
//
// An axis that starts faster than its split speed limit brakes at its split a_max while the other
// axis may speed up, which can leave the circle |v| ≤ v_max even from a start inside it. For such a
// start, splits that leave the circle do not count (the same search then finds the best split that
// stays inside). A start outside the circle cannot stay inside; each axis then first brakes to its
// split limit (planMotion1D).
// Units: m, s, m/s, m/s², in the field frame F. Not modelled: obstacles, rotation, jerk.
// planMotion2D and the arrival times are SSL_HD (host and CUDA device), defined once in
// model/robot_motion_2d_impl.hpp; sampling a Profile2D (positionAt...) is host-only.
#pragma once

#include "ssltool/core/host_device.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/model/robot_motion_1d.hpp"
#include "ssltool/model/robot_params.hpp"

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

#include "ssltool/model/robot_motion_2d_impl.hpp"
