// Tests of the robot's Kalman filter (lib/world/robot_filter.hpp): convergence on exact constant
// velocity detections, the orientation innovation through ±π, late measurements, and the
// orientation starting with the first detection that has one.
#include "ssltool/world/robot_filter.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "ssltool/core/angles.hpp"
#include "ssltool/params/params.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

using test::approx;

const TrackerParams& params() {
  static const TrackerParams p = Params::defaults().tracker;
  return p;
}

constexpr double kFrame = 1.0 / 75.0;  // [s]

}  // namespace

TEST_CASE("exact constant-velocity detections give the velocity and angular velocity", "[world][robot]") {
  const Vec2 v(1.2, -0.4);
  const double omega = -2.0;
  RobotFilter f(params(), 0.0, Vec2::Zero(), 0.5);
  for (int k = 1; k <= 75; ++k) {
    const double t = k * kFrame;
    f.update(params(), t, v * t, wrapAngle(0.5 + omega * t));
  }
  const RobotState s = f.stateAt(1.0);
  CHECK((s.vel - v).norm() <= 1e-3);
  CHECK(s.angular_velocity == approx(omega, 1e-2));
  CHECK((s.pos - v).norm() <= 1e-4);
  CHECK(std::abs(angleDifference(s.orientation, 0.5 + omega)) <= 1e-3);
}

TEST_CASE("an orientation detection across ±pi moves the estimate by the small step", "[world][robot]") {
  RobotFilter f(params(), 0.0, Vec2::Zero(), kPi - 0.05);
  f.update(params(), kFrame, Vec2::Zero(), -kPi + 0.05);  // 0.1 rad further CCW, across +π
  const RobotState s = f.stateAt(kFrame);
  // Moved toward the detection by a fraction of 0.1 rad, through π: not backwards by 2π − 0.1.
  const double moved = angleDifference(s.orientation, kPi - 0.05);
  CHECK(moved > 0.0);
  CHECK(moved < 0.1);
  CHECK(s.angular_velocity > 0.0);
  CHECK(s.orientation > -kPi);
  CHECK(s.orientation <= kPi);
}

TEST_CASE("a late detection updates the present state without moving its time", "[world][robot]") {
  RobotFilter f(params(), 0.0, Vec2::Zero(), 0.0);
  for (int k = 1; k <= 30; ++k) f.update(params(), k * kFrame, Vec2(k * kFrame, 0), 0.0);  // 1 m/s along x
  const double t = 30 * kFrame;
  // A detection from 5 ms ago, 1 cm off in y: the present state moves in y, the time stays.
  const Vec2 before = f.stateAt(t).pos;
  f.update(params(), t - 0.005, Vec2(t - 0.005, 0.01), std::nullopt);
  CHECK(f.time() == t);
  const Vec2 after = f.stateAt(t).pos;
  CHECK(after.y() > before.y());
  CHECK(after.y() < 0.01);
  CHECK(after.x() == approx(before.x(), 1e-3));  // in x it agreed with the extrapolation
}

TEST_CASE("a robot first seen without orientation starts its angle at the first one", "[world][robot]") {
  RobotFilter f(params(), 0.0, Vec2::Zero(), std::nullopt);
  CHECK_FALSE(f.hasOrientation());
  f.update(params(), kFrame, Vec2::Zero(), 2.0);
  CHECK(f.hasOrientation());
  CHECK(f.stateAt(kFrame).orientation == 2.0);
  CHECK(f.stateAt(kFrame).angular_velocity == 0.0);
}


// A robot standing still in a simulator without noise: the same detection every frame, at x = 0 and
// orientation 0. The estimate meets it (cv_covariance.hpp, kCvPosResolution, kCvVelResolution)
// instead of decaying towards it for ever: 0, not 1e-283, and at rest.
TEST_CASE("a robot resting at an exactly repeated detection reads that detection", "[world][robot]") {
  const Vec2 rest(0.0, -1.5);
  RobotFilter f(params(), 0.0, Vec2(2e-3, -1.5), 0.01);
  for (int k = 1; k <= 15 * 75; ++k) f.update(params(), k * kFrame, rest, 0.0);
  const RobotState s = f.stateAt(15.0);
  CHECK(s.pos.x() == 0.0);
  CHECK(s.pos.y() == rest.y());
  CHECK(s.orientation == 0.0);
  CHECK(s.vel.x() == 0.0);
  CHECK(s.vel.y() == 0.0);
  CHECK(s.angular_velocity == 0.0);
}

}  // namespace ssl
