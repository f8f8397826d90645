// The host-only Vec2 helpers of the ball model; the scalar model is in model/ball_model_impl.hpp.
#include "ssltool/model/ball_model.hpp"

namespace ssl {

Vec2 predictBallPosition(const BallParams& params, const Vec2& p0_F, const Vec2& v0_F, double t) {
  const double speed0 = v0_F.norm();
  const BallPhases ph = ballPhases(params, speed0);
  return p0_F + unitOrZero(v0_F) * ballDistanceAt(ph, params, t);
}

Vec2 predictBallVelocity(const BallParams& params, const Vec2& v0_F, double t) {
  const double speed0 = v0_F.norm();
  const BallPhases ph = ballPhases(params, speed0);
  return unitOrZero(v0_F) * ballSpeedAt(ph, params, t);
}

Vec2 ballStopPoint(const BallParams& params, const Vec2& p0_F, const Vec2& v0_F) {
  const BallPhases ph = ballPhases(params, v0_F.norm());
  return p0_F + unitOrZero(v0_F) * ph.stop_distance;
}

}  // namespace ssl
