// Tests of the two-phase straight ball model (lib/model/ball_model.hpp): hand-computed cases, a
// numerical integration of the speed against the closed-form distance, and a seeded random sweep.
//
// Units: m, s, m/s, m/s². The sweep's size and seed come from SSL_PROPERTY_COUNT / SSL_PROPERTY_SEED.
#include "ssltool/model/ball_model.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>

#include <catch2/catch.hpp>

#include "support/property.hpp"

#include "ssltool/params/params.hpp"
#include "ssltool/core/vec2.hpp"

namespace ssl {
namespace {

using test::approx;
using test::propertyCount;
using test::propertySeed;

BallParams defaultBall() { return Params::defaults().ball; }

// ∫₀ᵗ ballSpeedAt dt by the trapezoid rule with `steps` steps [m]. The speed is piecewise linear
// with two kinks (switch, stop), so the rule's error is at most |Δslope|·h²/8 per kink.
double integrateSpeed(const BallPhases& phases, const BallParams& params, double t_end, int steps) {
  const double h = t_end / steps;
  double sum = 0.5 * (ballSpeedAt(phases, params, 0.0) + ballSpeedAt(phases, params, t_end));
  for (int i = 1; i < steps; ++i) sum += ballSpeedAt(phases, params, i * h);
  return sum * h;
}

}  // namespace

// Hand computation for v0 = 2 m/s with the defaults (acc_slide −3, acc_roll −0.26, k_switch 0.64):
//   switch speed  = 0.64·2                      = 1.28 m/s
//   switch time   = (2 − 1.28)/3                = 0.24 s
//   switch dist.  = (2 + 1.28)/2 · 0.24         = 0.3936 m
//   roll time     = 1.28/0.26                   = 4.923076923 s
//   stop time     = 0.24 + 4.923076923          = 5.163076923 s
//   roll dist.    = 1.28²/(2·0.26) = 1.6384/0.52 = 3.150769231 m
//   stop dist.    = 0.3936 + 3.150769231        = 3.544369231 m
TEST_CASE("ball phases for 2 m/s with the defaults match the hand computation", "[model][ball]") {
  const BallParams params = defaultBall();
  REQUIRE(params.acc_slide == -3.0);
  REQUIRE(params.acc_roll == -0.26);
  REQUIRE(params.k_switch == 0.64);
  const BallPhases ph = ballPhases(params, 2.0);
  CHECK(ph.speed0 == approx(2.0, 1e-12));
  CHECK(ph.switch_speed == approx(1.28, 1e-12));
  CHECK(ph.switch_time == approx(0.24, 1e-12));
  CHECK(ph.switch_distance == approx(0.3936, 1e-12));
  CHECK(ph.stop_time == approx(5.163076923076923, 1e-9));
  CHECK(ph.stop_distance == approx(3.544369230769231, 1e-9));
}

// Sliding, t = 0.1 s: s = 2·0.1 − 3·0.1²/2 = 0.185 m, v = 2 − 3·0.1 = 1.7 m/s.
// Rolling, t = 1.24 s (1 s after the switch): s = 0.3936 + 1.28·1 − 0.26·1²/2 = 1.5436 m,
//   v = 1.28 − 0.26 = 1.02 m/s.
// Rolling, t = 3.24 s (3 s after the switch): s = 0.3936 + 1.28·3 − 0.26·9/2 = 3.0636 m, v = 0.5 m/s.
TEST_CASE("ball distance and speed in each phase", "[model][ball]") {
  const BallParams params = defaultBall();
  const BallPhases ph = ballPhases(params, 2.0);

  SECTION("before the start: at rest at the start, with the initial speed") {
    CHECK(ballDistanceAt(ph, params, -1.0) == approx(0.0, 1e-12));
    CHECK(ballDistanceAt(ph, params, 0.0) == approx(0.0, 1e-12));
    CHECK(ballSpeedAt(ph, params, 0.0) == approx(2.0, 1e-12));
  }
  SECTION("sliding") {
    CHECK(ballDistanceAt(ph, params, 0.1) == approx(0.185, 1e-12));
    CHECK(ballSpeedAt(ph, params, 0.1) == approx(1.7, 1e-12));
  }
  SECTION("at the switch both phases agree") {
    CHECK(ballDistanceAt(ph, params, 0.24) == approx(0.3936, 1e-12));
    CHECK(ballSpeedAt(ph, params, 0.24) == approx(1.28, 1e-12));
    CHECK(ballDistanceAt(ph, params, 0.24 + 1e-9) == approx(0.3936, 1e-8));
    CHECK(ballSpeedAt(ph, params, 0.24 + 1e-9) == approx(1.28, 1e-8));
  }
  SECTION("rolling") {
    CHECK(ballDistanceAt(ph, params, 1.24) == approx(1.5436, 1e-12));
    CHECK(ballSpeedAt(ph, params, 1.24) == approx(1.02, 1e-12));
    CHECK(ballDistanceAt(ph, params, 3.24) == approx(3.0636, 1e-12));
    CHECK(ballSpeedAt(ph, params, 3.24) == approx(0.5, 1e-12));
  }
  SECTION("after the stop the ball rests at the stop distance") {
    CHECK(ballDistanceAt(ph, params, ph.stop_time) == approx(3.544369230769231, 1e-9));
    CHECK(ballDistanceAt(ph, params, 100.0) == approx(3.544369230769231, 1e-9));
    CHECK(ballSpeedAt(ph, params, ph.stop_time) == approx(0.0, 1e-12));
    CHECK(ballSpeedAt(ph, params, 100.0) == approx(0.0, 1e-12));
    CHECK(ballSpeedAt(ph, params, ph.stop_time - 1e-3) == approx(0.26e-3, 1e-9));  // 0.26 m/s² · 1 ms
  }
}

// The inverses of the cases above: 0.185 m is reached at 0.1 s (sliding), 0.3936 m at 0.24 s (the
// switch), 1.5436 m at 1.24 s and 3.0636 m at 3.24 s (rolling), the stop distance at the stop time.
TEST_CASE("ball time to travel a distance in each phase and infinity beyond the stop", "[model][ball]") {
  const BallParams params = defaultBall();
  const BallPhases ph = ballPhases(params, 2.0);
  CHECK(ballTimeToTravel(ph, params, 0.0) == approx(0.0, 1e-12));
  CHECK(ballTimeToTravel(ph, params, -1.0) == approx(0.0, 1e-12));
  CHECK(ballTimeToTravel(ph, params, 0.185) == approx(0.1, 1e-12));
  CHECK(ballTimeToTravel(ph, params, 0.3936) == approx(0.24, 1e-12));
  CHECK(ballTimeToTravel(ph, params, 1.5436) == approx(1.24, 1e-9));
  CHECK(ballTimeToTravel(ph, params, 3.0636) == approx(3.24, 1e-9));
  // At the stop distance the speed is 0, so the time is sensitive: √(2·Δs/0.26) for an error Δs.
  CHECK(ballTimeToTravel(ph, params, ph.stop_distance) == approx(5.163076923076923, 1e-6));

  const double beyond = ballTimeToTravel(ph, params, ph.stop_distance + 1e-6);
  CAPTURE(beyond);
  CHECK(std::isinf(beyond));
  CHECK(beyond > 0);
  CHECK(std::isinf(ballTimeToTravel(ph, params, 10.0)));
}

// k_switch = 0: the ball slides all the way. v0 = 1.5 m/s: stop time = 1.5/3 = 0.5 s,
//   stop distance = 1.5²/(2·3) = 0.375 m; at 0.25 s: s = 1.5·0.25 − 1.5·0.25² = 0.28125 m, v = 0.75.
// k_switch = 1: the ball rolls from the start. v0 = 1.3 m/s: stop time = 1.3/0.26 = 5 s,
//   stop distance = 1.3²/(2·0.26) = 1.69/0.52 = 3.25 m; at 1 s: s = 1.3 − 0.13 = 1.17 m, v = 1.04.
TEST_CASE("ball with k_switch 0 (slides only) and 1 (rolls only)", "[model][ball]") {
  SECTION("k_switch = 0") {
    const BallParams params{-3.0, -0.26, 0.0};
    const BallPhases ph = ballPhases(params, 1.5);
    CHECK(ph.switch_speed == approx(0.0, 1e-12));
    CHECK(ph.switch_time == approx(0.5, 1e-12));
    CHECK(ph.stop_time == approx(0.5, 1e-12));
    CHECK(ph.switch_distance == approx(0.375, 1e-12));
    CHECK(ph.stop_distance == approx(0.375, 1e-12));
    CHECK(ballDistanceAt(ph, params, 0.25) == approx(0.28125, 1e-12));
    CHECK(ballSpeedAt(ph, params, 0.25) == approx(0.75, 1e-12));
    CHECK(ballDistanceAt(ph, params, 2.0) == approx(0.375, 1e-12));
    CHECK(ballSpeedAt(ph, params, 0.5 + 1e-9) == approx(0.0, 1e-12));
    CHECK(ballTimeToTravel(ph, params, 0.28125) == approx(0.25, 1e-12));
    CHECK(ballTimeToTravel(ph, params, 0.375) == approx(0.5, 1e-6));
    CHECK(std::isinf(ballTimeToTravel(ph, params, 0.376)));
  }
  SECTION("k_switch = 1") {
    const BallParams params{-3.0, -0.26, 1.0};
    const BallPhases ph = ballPhases(params, 1.3);
    CHECK(ph.switch_speed == approx(1.3, 1e-12));
    CHECK(ph.switch_time == approx(0.0, 1e-12));
    CHECK(ph.switch_distance == approx(0.0, 1e-12));
    CHECK(ph.stop_time == approx(5.0, 1e-12));
    CHECK(ph.stop_distance == approx(3.25, 1e-12));
    CHECK(ballDistanceAt(ph, params, 1.0) == approx(1.17, 1e-12));
    CHECK(ballSpeedAt(ph, params, 1.0) == approx(1.04, 1e-12));
    CHECK(ballTimeToTravel(ph, params, 1.17) == approx(1.0, 1e-12));
    CHECK(ballTimeToTravel(ph, params, 3.25) == approx(5.0, 1e-6));
    CHECK(std::isinf(ballTimeToTravel(ph, params, 3.26)));
  }
}

TEST_CASE("ball at rest stays where it is", "[model][ball]") {
  const BallParams params = defaultBall();
  const BallPhases ph = ballPhases(params, 0.0);
  CHECK(ph.switch_time == approx(0.0, 1e-12));
  CHECK(ph.stop_time == approx(0.0, 1e-12));
  CHECK(ph.stop_distance == approx(0.0, 1e-12));
  CHECK(ballDistanceAt(ph, params, 1.0) == approx(0.0, 1e-12));
  CHECK(ballSpeedAt(ph, params, 1.0) == approx(0.0, 1e-12));
  CHECK(ballTimeToTravel(ph, params, 0.0) == approx(0.0, 1e-12));
  CHECK(std::isinf(ballTimeToTravel(ph, params, 0.01)));

  const Vec2 p0(1.0, -2.0);
  const Vec2 at = predictBallPosition(params, p0, Vec2::Zero(), 3.0);
  CHECK(at.x() == approx(1.0, 1e-12));
  CHECK(at.y() == approx(-2.0, 1e-12));
  CHECK(predictBallVelocity(params, Vec2::Zero(), 3.0).norm() == approx(0.0, 1e-12));
  CHECK((ballStopPoint(params, p0, Vec2::Zero()) - p0).norm() == approx(0.0, 1e-12));
}

// v0 = (1.2, −1.6) m/s has speed 2 m/s and direction (0.6, −0.8), so the scalar numbers of the
// 2 m/s case apply along that line: at 1.24 s, s = 1.5436 m, v = 1.02 m/s; stop at 3.544369231 m.
TEST_CASE("ball 2D functions move along the kick direction", "[model][ball]") {
  const BallParams params = defaultBall();
  const Vec2 p0(-1.0, 0.5);
  const Vec2 v0(1.2, -1.6);

  const Vec2 p = predictBallPosition(params, p0, v0, 1.24);
  CHECK(p.x() == approx(-1.0 + 0.6 * 1.5436, 1e-12));
  CHECK(p.y() == approx(0.5 - 0.8 * 1.5436, 1e-12));

  const Vec2 v = predictBallVelocity(params, v0, 1.24);
  CHECK(v.x() == approx(0.6 * 1.02, 1e-12));
  CHECK(v.y() == approx(-0.8 * 1.02, 1e-12));

  const Vec2 stop = ballStopPoint(params, p0, v0);
  CHECK(stop.x() == approx(-1.0 + 0.6 * 3.544369230769231, 1e-9));
  CHECK(stop.y() == approx(0.5 - 0.8 * 3.544369230769231, 1e-9));

  // Before the kick: at p0 with v0; long after: at the stop point, at rest.
  CHECK((predictBallPosition(params, p0, v0, -0.5) - p0).norm() == approx(0.0, 1e-12));
  CHECK((predictBallVelocity(params, v0, 0.0) - v0).norm() == approx(0.0, 1e-12));
  CHECK((predictBallPosition(params, p0, v0, 60.0) - stop).norm() == approx(0.0, 1e-12));
  CHECK(predictBallVelocity(params, v0, 60.0).norm() == approx(0.0, 1e-12));

  // A kick along −x only moves in x.
  const Vec2 q = predictBallPosition(params, p0, Vec2(-2.0, 0.0), 0.1);
  CHECK(q.x() == approx(-1.0 - 0.185, 1e-12));
  CHECK(q.y() == approx(0.5, 1e-12));
}

// Forward integration: the distance is the integral of the speed. Trapezoid rule, h = t/200000;
// error ≤ (|−3 + 0.26| + 0.26)·h²/8 < 3·h² (two kinks).
TEST_CASE("ball distance equals the integrated speed", "[model][ball][integration]") {
  const BallParams params = defaultBall();
  const BallPhases ph = ballPhases(params, 2.0);
  for (const double t : {0.1, 0.24, 1.0, 1.24, 3.24, 5.0, ph.stop_time, 8.0}) {
    CAPTURE(t);
    constexpr int kSteps = 200000;
    const double h = t / kSteps;
    const double integrated = integrateSpeed(ph, params, t, kSteps);
    CHECK(integrated == approx(ballDistanceAt(ph, params, t), 3.0 * h * h + 1e-12));
  }
}

// Seeded sweep over kick speeds [0, 8] m/s and ball parameters around the defaults: the distance is
// the integrated speed, ballTimeToTravel inverts ballDistanceAt, and the phases are consistent.
TEST_CASE("ball model properties over random kicks", "[model][ball][property]") {
  const std::uint64_t count = propertyCount(200);
  const std::uint64_t seed = propertySeed();
  INFO("SSL_PROPERTY_SEED=" << seed << " SSL_PROPERTY_COUNT=" << count);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> speed(0.0, 8.0);         // [m/s]
  std::uniform_real_distribution<double> slide(-6.0, -0.5);       // [m/s²]
  std::uniform_real_distribution<double> roll(-0.6, -0.05);       // [m/s²]
  std::uniform_real_distribution<double> k_switch(0.0, 1.0);      // [1]
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  for (std::uint64_t i = 0; i < count; ++i) {
    const BallParams params{slide(rng), roll(rng), k_switch(rng)};
    const double v0 = speed(rng);
    const double t = unit(rng) * 1.2 * (v0 / -params.acc_roll);  // also past the stop, sometimes
    CAPTURE(i, params.acc_slide, params.acc_roll, params.k_switch, v0, t);
    const BallPhases ph = ballPhases(params, v0);

    // Phases: switch speed k·v0; switch and stop ordered; the stop distance matches the two ramps.
    REQUIRE(ph.switch_speed == approx(params.k_switch * v0, 1e-12));
    REQUIRE(ph.switch_time <= ph.stop_time);
    REQUIRE(ph.switch_distance <= ph.stop_distance);
    REQUIRE(ph.stop_distance ==
            approx((v0 * v0 - ph.switch_speed * ph.switch_speed) / (-2.0 * params.acc_slide) +
                       ph.switch_speed * ph.switch_speed / (-2.0 * params.acc_roll),
                   1e-9));

    // Distance = ∫ speed (trapezoid, 20000 steps): the rule's error is at most |Δslope|·h²/8 per
    // kink (switch: |acc_slide − acc_roll|, stop: |acc_roll|), plus rounding of the sum.
    constexpr int kSteps = 20000;
    const double h = t / kSteps;
    const double integrated = integrateSpeed(ph, params, t, kSteps);
    const double distance = ballDistanceAt(ph, params, t);
    const double rule_error = (-params.acc_slide - 2.0 * params.acc_roll) * h * h / 8.0;
    REQUIRE(integrated == approx(distance, rule_error + 1e-12 * (1.0 + distance)));

    // The time to travel that distance is t again while moving (not after the stop).
    if (t < ph.stop_time && ballSpeedAt(ph, params, t) > 1e-3) {
      REQUIRE(ballTimeToTravel(ph, params, distance) == approx(t, 1e-8 * (1.0 + t)));
    }
    REQUIRE(std::isinf(ballTimeToTravel(ph, params, ph.stop_distance * (1 + 1e-9) + 1e-9)));
  }
}

}  // namespace ssl
