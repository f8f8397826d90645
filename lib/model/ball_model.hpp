// The two-phase straight ball model: the ball slides, then rolls, on a straight line, until it stops.
//
// A ball kicked flat with speed v0 first slides with constant deceleration |acc_slide| until its speed
// has fallen to k_switch·v0, then rolls with |acc_roll| until it stops (ssl-facts.md §2: TIGERs'
// FlatBallTrajectory for zero spin, ssl-vision's SSL_BallModelStraightTwoPhase). Units: m, s, m/s,
// m/s²; positions in the field frame F. Not modelled: chips, spin, collisions, the field's border.
//
// Scalar functions work along the path (distance s ≥ 0 from the start, speed ≥ 0); the Vec2
// functions place that on the line p0 + s·v0/|v0|. The scalar functions are SSL_HD (host and CUDA
// device), defined once in model/ball_model_impl.hpp; the Vec2 ones are host-only (ball_model.cpp).
#pragma once

#include "ssltool/core/host_device.hpp"
#include "ssltool/core/vec2.hpp"
#include "ssltool/model/ball_params.hpp"

namespace ssl {

/// The two phases of a kicked ball, as times and distances along its path (from speed0 ≥ 0).
struct BallPhases {
  double speed0 = 0;         ///< initial speed [m/s]
  double switch_speed = 0;   ///< speed where sliding turns to rolling = k_switch·speed0 [m/s]
  double switch_time = 0;    ///< end of sliding [s]
  double switch_distance = 0;///< distance slid [m]
  double stop_time = 0;      ///< when the ball comes to rest [s]
  double stop_distance = 0;  ///< total distance travelled [m]
};

/// The phases of a ball starting at `speed0` [m/s]. @pre speed0 ≥ 0 and finite; params validated.
SSL_HD inline BallPhases ballPhases(const BallParams& params, double speed0);

/// The phases of a ball that is at `speed` [m/s] now and slides until `switch_speed` (already
/// rolling when switch_speed ≥ speed), e.g. one part way along its path (the simulator's step).
/// ballPhases(params, v0) is ballPhasesFrom(params, v0, k_switch·v0). @pre 0 ≤ switch_speed, speed finite.
SSL_HD inline BallPhases ballPhasesFrom(const BallParams& params, double speed, double switch_speed);

/// Distance travelled along the path after `t` seconds (constant after the stop; 0 for t ≤ 0).
SSL_HD inline double ballDistanceAt(const BallPhases& phases, const BallParams& params, double t);

/// Speed after `t` seconds (0 after the stop; speed0 for t ≤ 0).
SSL_HD inline double ballSpeedAt(const BallPhases& phases, const BallParams& params, double t);

/// Time the ball needs to travel `distance` ≥ 0 along its path; +infinity when it stops before.
SSL_HD inline double ballTimeToTravel(const BallPhases& phases, const BallParams& params, double distance);

/// The paper's predictBallPosition(P0, v0, t): the ball's position at time `t` [m, field frame].
Vec2 predictBallPosition(const BallParams& params, const Vec2& p0_F, const Vec2& v0_F, double t);

/// The paper's predictBallVelocity(v0, t): the ball's velocity at time `t` [m/s, field frame].
Vec2 predictBallVelocity(const BallParams& params, const Vec2& v0_F, double t);

/// Where the ball comes to rest [m, field frame].
Vec2 ballStopPoint(const BallParams& params, const Vec2& p0_F, const Vec2& v0_F);

}  // namespace ssl

#include "ssltool/model/ball_model_impl.hpp"
