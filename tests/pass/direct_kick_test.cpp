#include "ssltool/pass/direct_kick.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "pass/pass_support.hpp"
#include "support/property.hpp"

#include "ssltool/core/angles.hpp"

namespace ssl {
namespace {

TEST_CASE("the direct shot fires at the first heading whose kick would score, rotating at 4 rad/s") {
  const PassSetup setup = test::defaultPassSetup();
  // The carrier (id 0) at (2.885, 0.6), the ball at its front; no opponents: the whole goal is open.
  const PassFrame frame = test::frameOf(setup, test::passState(Vec2(3.0, 0.6), {}, {}));
  const PassContext& ctx = frame.context();
  const Vec2 centre = ctx.our[ctx.carrier].pos;
  const double r = 0.09 + 0.0215, v = 6.0, kick_delay = 0.02;
  const double omega = -4.0, dt = 1.0 / 74.0, theta0 = 1.2;  // turning clockwise towards the goal
  // Independently: the ball leaves from the front at θ + ω·kick_delay, along that heading plus
  // atan2(ω·r, v); it scores when that direction lies between the posts (less a ball radius) seen
  // from the kick point.
  auto scores = [&](double heading) {
    const double theta = heading + omega * kick_delay;
    const Vec2 from = centre + r * Vec2(std::cos(theta), std::sin(theta));
    const double dir = theta + std::atan2(omega * r, v);
    const double hi = std::atan2(0.8785 - from.y(), 6.0 - from.x()), lo = std::atan2(-0.8785 - from.y(), 6.0 - from.x());
    return dir > lo && dir < hi;
  };
  int expected = -1, naive = -1;
  for (int k = 0; k < 200; ++k) {
    const double heading = theta0 + omega * k * dt;
    if (expected < 0 && scores(heading)) expected = k;
    if (naive < 0 && std::abs(std::atan2(0.0 - centre.y(), 6.0 - centre.x()) - heading) < 0.2) naive = k;
  }
  REQUIRE(expected > 0);
  int fired = -1;
  for (int k = 0; k < 200 && fired < 0; ++k) {
    if (checkDirectKick(frame, theta0 + omega * k * dt, omega).shot) fired = k;
  }
  CHECK(fired == expected);
  // The rotation's lead (0.08 rad of delay and 0.074 rad of the ball's sideways speed) fires it
  // frames before the heading itself points into the goal.
  CHECK(fired < naive);
  // Standing still, pointing at the goal's centre: a shot; pointing away: none.
  CHECK(checkDirectKick(frame, std::atan2(-0.6, 3.115), 0.0).shot);
  CHECK_FALSE(checkDirectKick(frame, 2.0, 0.0).shot);
}

TEST_CASE("the direct pass: the ray passes a receiver who gets there first") {
  const PassSetup setup = test::defaultPassSetup();
  const PassFrame frame = test::frameOf(setup, test::passState(Vec2(-2.0, 0.0), {Vec2(1.0, 2.0)}, {Vec2(-1.0, -2.5)}));
  const Vec2 from = frame.context().our[frame.context().carrier].pos;
  const double at_receiver = std::atan2(2.0 - from.y(), 1.0 - from.x());
  const DirectKick kick = checkDirectKick(frame, at_receiver, 0.0);
  CHECK(kick.pass);
  CHECK(kick.receiver == 1);
  CHECK(kick.margin >= setup.pass.margin_threshold);
  CHECK_FALSE(checkDirectKick(frame, at_receiver + 1.0, 0.0).pass);
  // An opponent on the line: no direct pass.
  const PassFrame blocked =
      test::frameOf(setup, test::passState(Vec2(-2.0, 0.0), {Vec2(1.0, 2.0)}, {Vec2(-0.5, 1.0)}));
  CHECK_FALSE(checkDirectKick(blocked, at_receiver, 0.0).pass);
}

}  // namespace
}  // namespace ssl
