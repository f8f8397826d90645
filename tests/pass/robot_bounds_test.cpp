#include "ssltool/pass/robot_bounds.hpp"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "pass/pass_support.hpp"
#include "support/property.hpp"

#include "ssltool/model/robot_motion_2d.hpp"
#include "ssltool/pass/pass_cells.hpp"
#include "ssltool/predict/pursuit.hpp"

namespace ssl {
namespace {

using test::approx;

// The bounds are compared with the full prediction to this much [s] (its own tolerances are 1e-5 s).
constexpr double kTimeSlack_s = 1e-4;

TEST_CASE("the robot time bounds in closed form") {
  const RobotParams limits{3.0, 3.5};
  // From rest: 1 m < 9/7 m is reached accelerating, √(2/3.5) = 0.75593 s.
  CHECK(reachTimeLowerBound(1.0, 0.0, limits) == approx(std::sqrt(2.0 / 3.5), 1e-12));
  // 3 m: 9/7 m in 6/7 s, then 12/7 m at 3 m/s in 4/7 s: 10/7 s.
  CHECK(reachTimeLowerBound(3.0, 0.0, limits) == approx(10.0 / 7.0, 1e-12));
  CHECK(reachDistanceUpperBound(10.0 / 7.0, 0.0, limits) == approx(3.0, 1e-12));
  // Rest to rest over 3 m > 9/3.5 m: 3/3 + 3/3.5 = 1.857 s; over 1 m: 2·√(1/3.5) = 1.069 s.
  CHECK(restToRestTime(3.0, limits) == approx(1.0 + 3.0 / 3.5, 1e-12));
  CHECK(restToRestTime(1.0, limits) == approx(2.0 * std::sqrt(1.0 / 3.5), 1e-12));
  // Moving at 2 m/s away from a point 1 m behind: brake 4/7 s over 4/7 m, then 11/7 m rest to rest.
  CHECK(arrivalTimeUpperBound(Vec2(0, 0), Vec2(2, 0), Vec2(-1, 0), limits) ==
        approx(2.0 / 3.5 + 2.0 * std::sqrt((11.0 / 7.0) / 3.5), 1e-12));
}

TEST_CASE("the bounds against the full prediction on random states (never wrong in their direction)") {
  const std::uint64_t seed = test::propertySeed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), unit(-1.0, 1.0), limit(0.5, 4.0);
  const std::uint64_t count = test::propertyCount(2000);
  int upper_moving_checked = 0, upper_moving_below = 0;
  for (std::uint64_t n = 0; n < count; ++n) {
    const RobotParams limits{limit(rng), limit(rng)};
    const Vec2 p0(pos(rng), pos(rng)), target(pos(rng), pos(rng));
    Vec2 v0(unit(rng), unit(rng));
    v0 *= limits.v_max * std::abs(unit(rng)) / std::max(1e-9, v0.norm());
    Vec2 vt(unit(rng), unit(rng));
    vt *= limits.v_max * std::abs(unit(rng)) / std::max(1e-9, vt.norm());
    CAPTURE(seed, n, limits.v_max, limits.a_max, p0.x(), p0.y(), v0.x(), v0.y(), target.x(), target.y());
    // Lower bound ≤ the 2D planner's time to the target, whatever the arrival velocity.
    const double full = predictRobotArrivalTime(p0, v0, target, vt, limits);
    CHECK(reachTimeLowerBound((target - p0).norm(), v0.norm(), limits) <= full + kTimeSlack_s);
    // Upper bound ≥ the planner's time to stand on the target, from rest (the straight run is in its family).
    const double from_rest = predictRobotArrivalTime(p0, Vec2::Zero(), target, Vec2::Zero(), limits);
    CHECK(arrivalTimeUpperBound(p0, Vec2::Zero(), target, limits) >= from_rest - kTimeSlack_s);
    // Moving starts: the bound is a feasible motion (brake, then straight); the planner's family
    // (two synchronised axes) may be slower than it, never faster than the lower bound.
    const double at_rest_full = predictRobotArrivalTime(p0, v0, target, Vec2::Zero(), limits);
    const double upper = arrivalTimeUpperBound(p0, v0, target, limits);
    CHECK(upper >= reachTimeLowerBound((target - p0).norm(), v0.norm(), limits) - kTimeSlack_s);
    ++upper_moving_checked;
    upper_moving_below += upper < at_rest_full - kTimeSlack_s ? 1 : 0;
  }
  INFO("moving starts where the planner is slower than the brake-then-straight bound: " << upper_moving_below << " of "
                                                                                         << upper_moving_checked);
  CHECK(upper_moving_checked == static_cast<int>(count));
}

TEST_CASE("the flat interception margin against the predict library's interception on random passes") {
  const std::uint64_t seed = test::propertySeed();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> px(-5.0, 5.0), py(-4.0, 4.0), unit(-1.0, 1.0);
  const Params params = Params::defaults();
  const PassSetup setup = test::defaultPassSetup();
  const std::uint64_t count = test::propertyCount(400);
  int intercepted = 0;
  for (std::uint64_t n = 0; n < count; ++n) {
    const Vec2 ball(px(rng), py(rng)), receive(px(rng), py(rng)), opp(px(rng), py(rng));
    const double d = (receive - ball).norm();
    if (d < 0.5) continue;
    Vec2 opp_vel(unit(rng), unit(rng));
    opp_vel *= params.robot.v_max * std::abs(unit(rng)) / std::max(1e-9, opp_vel.norm());
    WorldState state = test::passState(ball, {}, {opp});
    state.robots.back().vel = opp_vel;
    const PassFrame frame = test::frameOf(setup, state);
    const Vec2 u = (receive - ball) / d;
    const double v0 = std::min(detail::pass_cells::flatKickSpeedArriving(params.ball, d, setup.pass.max_receive_speed),
                               setup.pass.max_flat_speed);
    const BallPhases phases = ballPhases(params.ball, v0);
    if (!std::isfinite(ballTimeToTravel(phases, params.ball, d))) continue;
    const double margin = detail::pass_cells::flatInterceptionMargin(frame.context(), ball, u, d, phases);
    // The predict library: the opponent intercepts the rolling ball (at rest on its path, no later
    // than the ball) at a point before the receive point: then the bound's margin is below 0.
    PursuitScenario sc;
    sc.ball_pos = ball;
    sc.ball_vel = v0 * u;
    sc.robot_pos = opp;
    sc.robot_vel = opp_vel;
    const PursuitResult r = predictInterception(params, sc, SearchMethod::kFast);
    const bool before = !r.ball_stopped && !r.out_of_field && (r.point - ball).norm() <= d;
    CAPTURE(seed, n, ball.x(), ball.y(), receive.x(), receive.y(), opp.x(), opp.y(), r.time, margin);
    if (before) {
      ++intercepted;
      CHECK(margin <= 0.0);
    }
  }
  CHECK(intercepted > 10);
}

}  // namespace
}  // namespace ssl
