#include "ssltool/predict/pursuit.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "support/property.hpp"
#include "support/random_scenarios.hpp"

#include "ssltool/core/angles.hpp"
#include "ssltool/core/bounds.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/model/robot_motion_2d.hpp"
#include "ssltool/params/params.hpp"

namespace ssl {
namespace {

int propertyCount(int fallback) { return static_cast<int>(test::propertyCount(static_cast<std::uint64_t>(fallback))); }
unsigned propertySeed() { return static_cast<unsigned>(test::propertySeed(20251)); }
using test::randomScenario;

}  // namespace

TEST_CASE("detour cost is eq. (4)", "[predict][pursuit]") {
  PursuitParams p;
  p.w1 = 0.5;
  p.w2 = 0.5;
  const Vec2 ball(0, 0), vel(0, 1);
  // Behind the ball (robot at −y, ball moving +y): θ = 0, cost 0.
  CHECK(detourCost(p, {0, -1}, ball, vel) == Approx(0.0).margin(1e-15));
  // In front at r = 1: θ = π, cost = 0.5·e^(−2)·2 = 0.135335.
  CHECK(detourCost(p, {0, 1}, ball, vel) == Approx(0.5 * std::exp(-2.0) * 2.0).margin(1e-12));
  // Beside at r = 0.5: θ = π/2, cost = 0.5·e^(−1)·1 = 0.183940.
  CHECK(detourCost(p, {0.5, 0}, ball, vel) == Approx(0.5 * std::exp(-1.0)).margin(1e-12));
  // Ball at rest or robot on the ball: θ undefined, no cost.
  CHECK(detourCost(p, {0, 1}, ball, {0, 0}) == 0.0);
  CHECK(detourCost(p, ball, ball, vel) == 0.0);
}

TEST_CASE("a robot on a resting ball gets it at once", "[predict][pursuit]") {
  const Params params = Params::defaults();
  PursuitScenario sc;
  sc.ball_pos = {1, 1};
  sc.robot_pos = {1, 1};
  for (SearchMethod m : {SearchMethod::kScan, SearchMethod::kFast}) {
    const PursuitResult r = predictPursuit(params, sc, m);
    CHECK(r.time == Approx(0.0).margin(1e-12));
    CHECK((r.point - sc.ball_pos).norm() < 1e-12);
  }
}

TEST_CASE("a resting ball: pursuit and interception are the robot's time to it at rest", "[predict][pursuit]") {
  // Ball at rest 2 m from a robot at rest: 1D triangle time 2·sqrt(d/a) = 2·sqrt(2/3.5) = 1.51186 s.
  const Params params = Params::defaults();
  PursuitScenario sc;
  sc.ball_pos = {2, 0};
  sc.robot_pos = {0, 0};
  for (SearchMethod m : {SearchMethod::kScan, SearchMethod::kFast}) {
    for (PredictMode mode : {PredictMode::kPursuit, PredictMode::kIntercept}) {
      const PursuitResult r = predict(params, sc, mode, m);
      CAPTURE(toString(m), toString(mode));
      CHECK(r.time == Approx(2.0 * std::sqrt(2.0 / 3.5)).margin(1e-9));
      CHECK(r.ball_stopped);
      CHECK_FALSE(r.out_of_field);
      CHECK((r.point - sc.ball_pos).norm() < 1e-12);
    }
  }
}

TEST_CASE("the fast pursuit lands on T(t) = t with matched velocity", "[predict][pursuit]") {
  const Params params = Params::defaults();
  PursuitScenario sc;
  sc.ball_vel = {0, 1.5};
  sc.robot_pos = {0, -1};  // behind the ball: no detour cost
  const PursuitResult r = predictPursuit(params, sc, SearchMethod::kFast);
  REQUIRE_FALSE(r.ball_stopped);
  REQUIRE_FALSE(r.out_of_field);
  CHECK(r.detour_cost == Approx(0.0).margin(1e-12));
  // The point is where the ball is at t = time − t_thres (the robot arrives within the acceptance
  // threshold after the ball; at most the refinement tolerance earlier).
  const double t_ball = r.time - params.pursuit.t_thres;
  const Vec2 p_ball = predictBallPosition(params.ball, sc.ball_pos, sc.ball_vel, t_ball);
  CHECK((r.point - p_ball).norm() <= sc.ball_vel.norm() * kFastTimeTolerance_s + 1e-9);
  CHECK((r.robot_velocity - r.ball_velocity).norm() < 1e-12);
  CHECK(r.time == Approx(predictRobotArrivalTime(sc.robot_pos, sc.robot_vel, r.point, r.robot_velocity, params.robot))
                      .margin(2 * kFastTimeTolerance_s));
  CHECK(r.iterations > 0);
}

TEST_CASE("behind the ball is faster than in front of it (the paper's Fig. 6)", "[predict][pursuit]") {
  const Params params = Params::defaults();
  PursuitScenario behind, front;
  behind.ball_vel = front.ball_vel = {0, 1.5};
  behind.robot_pos = {0, -0.8};
  front.robot_pos = {0, 0.8};
  const PursuitResult rb = predictPursuit(params, behind, SearchMethod::kFast);
  const PursuitResult rf = predictPursuit(params, front, SearchMethod::kFast);
  CHECK(rb.time < rf.time);
  CHECK(rf.detour_cost > 0.0);
  CHECK(rb.detour_cost == Approx(0.0).margin(1e-12));
}

TEST_CASE("a ball leaving the field is flagged with the last point inside", "[predict][pursuit]") {
  const Params params = Params::defaults();
  PursuitScenario sc;
  sc.ball_pos = {5.5, 0};
  sc.ball_vel = {4, 0};     // reaches the goal line x = 6 within 0.13 s
  sc.robot_pos = {-5, 3};   // far away
  for (SearchMethod m : {SearchMethod::kScan, SearchMethod::kFast}) {
    const PursuitResult r = predictPursuit(params, sc, m);
    CAPTURE(toString(m));
    CHECK(r.out_of_field);
    CHECK_FALSE(r.ball_stopped);
    CHECK(isInsideField(params.field, r.point));
    CHECK(r.point.x() > 5.9);
  }
}

TEST_CASE("a fast ball is met once it has slowed to v_max", "[predict][pursuit]") {
  Params params = Params::defaults();
  params.robot.v_max = 1.0;
  PursuitScenario sc;
  sc.ball_vel = {3, 0};
  sc.ball_pos = {-3, 0};
  sc.robot_pos = {-3.2, 0};
  const PursuitResult r = predictPursuit(params, sc, SearchMethod::kFast);
  CHECK(r.ball_velocity.norm() <= params.robot.v_max + 1e-9);
  CHECK(r.robot_velocity.norm() <= params.robot.v_max + 1e-9);
}

TEST_CASE("best mode takes the smaller time and names it", "[predict][pursuit]") {
  const Params params = Params::defaults();
  PursuitScenario sc;
  sc.ball_vel = {0, 1.5};
  sc.robot_pos = {0, 2.5};  // in front: interception is quicker than going round
  const PursuitResult p = predict(params, sc, PredictMode::kPursuit, SearchMethod::kFast);
  const PursuitResult i = predict(params, sc, PredictMode::kIntercept, SearchMethod::kFast);
  const PursuitResult b = predict(params, sc, PredictMode::kBest, SearchMethod::kFast);
  CHECK(b.time == std::min(p.time, i.time));
  CHECK(b.mode == (i.time < p.time ? PredictMode::kIntercept : PredictMode::kPursuit));
  CHECK(b.iterations == p.iterations + i.iterations);
}

TEST_CASE("scan and fast agree on random scenarios", "[predict][pursuit][property]") {
  const Params params = Params::defaults();
  const double tol_t = params.pursuit.dt + params.pursuit.t_thres;
  std::mt19937_64 rng(propertySeed());
  const int n = propertyCount(10000);
  int checked = 0;
  int flag_mismatches = 0;
  int disagreements = 0;
  for (int i = 0; i < n; ++i) {
    const PursuitScenario sc = randomScenario(rng);
    for (PredictMode mode : {PredictMode::kPursuit, PredictMode::kIntercept}) {
      const PursuitResult scan = predict(params, sc, mode, SearchMethod::kScan);
      const PursuitResult fast = predict(params, sc, mode, SearchMethod::kFast);
      INFO("scenario " << i << ": ball " << sc.ball_pos.transpose() << " v " << sc.ball_vel.transpose() << ", robot "
                       << sc.robot_pos.transpose() << " v " << sc.robot_vel.transpose() << ", mode "
                       << toString(mode));
      CAPTURE(scan.time, fast.time, scan.ball_stopped, fast.ball_stopped, scan.out_of_field, fast.out_of_field);
      REQUIRE(std::isfinite(fast.time));
      REQUIRE(fast.time >= 0);
      // The flags may differ where the catch is within a step of the stop or the field line (the
      // scan sees the grid, the fast method the exact end); the time and point may not.
      flag_mismatches += scan.ball_stopped != fast.ball_stopped || scan.out_of_field != fast.out_of_field;
      const double ball_speed = std::max(scan.ball_velocity.norm(), sc.ball_vel.norm());
      const bool agree = std::abs(scan.time - fast.time) <= tol_t + 1e-9 &&
                         (scan.point - fast.point).norm() <= ball_speed * tol_t + 1e-9;
      CHECK(agree);
      disagreements += !agree;
      ++checked;
    }
  }
  CHECK(checked == 2 * n);
  CHECK(flag_mismatches <= std::max(1, n / 100));
  // Every one: close to a crossing the fast method walks the scan's own grid, and far from one it
  // steps only as far as the gap cannot close (100,000 scenarios of three seeds agree too).
  CHECK(disagreements == 0);
}

TEST_CASE("the robot's motion time reported is the robot's time to the point, bit for bit", "[predict][pursuit][property]") {
  // The search hands its own evaluation at the accepted point to the result instead of computing it
  // again: it must be the very number a fresh query gives (robots over v_max included).
  const Params params = Params::defaults();
  std::mt19937_64 rng(propertySeed());
  const int n = propertyCount(2000);
  for (int i = 0; i < n; ++i) {
    PursuitScenario sc = randomScenario(rng);
    if (i % 3 == 0) sc.robot_vel *= 2.5;  // up to 5 m/s: starts above v_max
    for (SearchMethod method : {SearchMethod::kScan, SearchMethod::kFast}) {
      for (PredictMode mode : {PredictMode::kPursuit, PredictMode::kIntercept}) {
        const PursuitResult r = predict(params, sc, mode, method);
        CAPTURE(i, toString(method), toString(mode), r.time, r.robot_motion_time);
        const double fresh = predictRobotArrivalTime(sc.robot_pos, sc.robot_vel, r.point, r.robot_velocity, params.robot);
        REQUIRE(r.robot_motion_time == fresh);
        REQUIRE(r.time >= r.robot_motion_time + r.detour_cost);
      }
    }
  }
}

TEST_CASE("a warm-started pursuit finds the cold search's crossing whatever the hint", "[predict][pursuit][property]") {
  // The hint only says where to look first: a good one (the crossing itself, or near it), a bad one
  // or nonsense (past the ball's stop, before the start, a wrong slope) must all give the cold
  // search's first accepted grid point and its crossing within kFastTimeTolerance_s.
  const Params params = Params::defaults();
  const double tol_t = params.pursuit.dt + params.pursuit.t_thres;
  std::mt19937_64 rng(propertySeed());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = propertyCount(3000);
  int warm_evaluations = 0, cold_evaluations = 0, off_cold = 0;
  for (int i = 0; i < n; ++i) {
    const PursuitScenario sc = randomScenario(rng);
    const PursuitResult cold = predictPursuit(params, sc, SearchMethod::kFast);
    const PursuitResult scan = predictPursuit(params, sc, SearchMethod::kScan);
    // The cold search's crossing, as a neighbour would leave it in the hint.
    PursuitHint exact;
    predictPursuit(params, sc, SearchMethod::kFast, &exact);
    PursuitHint hint;
    switch (i % 4) {
      case 0: hint = exact; break;
      case 1: hint.push(exact.t[0] + 0.02 * (unit(rng) - 0.5), exact.slope); break;  // near it
      case 2: hint.push(6.0 * unit(rng) - 0.5, -2.0 * unit(rng)); break;             // anywhere
      default:                                                                        // a row's history
        hint.push(exact.t[0] + 0.3 * unit(rng), std::numeric_limits<double>::infinity());
        hint.push(exact.t[0] + 0.1 * unit(rng), 0.5);  // a slope of the wrong sign is not used
        hint.push(exact.t[0] - 0.1 * unit(rng), std::nan(""));
    }
    const double hint_estimate = hint.estimate();
    const PursuitResult warm = predictPursuit(params, sc, SearchMethod::kFast, &hint);
    INFO("scenario " << i << ": ball " << sc.ball_pos.transpose() << " v " << sc.ball_vel.transpose() << ", robot "
                     << sc.robot_pos.transpose() << " v " << sc.robot_vel.transpose() << ", hint " << hint_estimate);
    CAPTURE(cold.time, warm.time, scan.time, cold.point.transpose(), warm.point.transpose());
    REQUIRE(warm.ball_stopped == cold.ball_stopped);
    REQUIRE(warm.out_of_field == cold.out_of_field);
    REQUIRE((warm.point - cold.point).norm() <= sc.ball_vel.norm() * kFastTimeTolerance_s + 1e-9);
    REQUIRE(std::abs(warm.time - scan.time) <= tol_t + 1e-9);
    // Both bracket the crossing to kFastTimeTolerance_s; where the robot's time there changes
    // faster than the ball's (steep where the robot's best split flips) the warm search brackets as
    // the cold one does (kSteepGapSlope), so only a misjudged slope leaves a time further off.
    off_cold += std::abs(warm.time - cold.time) > kFastTimeTolerance_s;
    REQUIRE(warm.robot_motion_time ==
            predictRobotArrivalTime(sc.robot_pos, sc.robot_vel, warm.point, warm.robot_velocity, params.robot));
    // The hint now holds this problem's crossing (∞ where the ball got away).
    if (cold.ball_stopped || cold.out_of_field) {
      CHECK(hint.t[0] == std::numeric_limits<double>::infinity());
    } else if (std::isfinite(exact.t[0])) {
      CHECK(std::abs(hint.t[0] - exact.t[0]) <= kFastTimeTolerance_s);
    }
    if (i % 4 == 0) {
      warm_evaluations += warm.iterations;
      cold_evaluations += cold.iterations;
    }
  }
  CHECK(off_cold <= std::max(1, n / 1000));  // none of 20,000 (SSL_PROPERTY_COUNT=20000)
  // Given its own crossing, the search needs fewer full evaluations than from the start.
  CHECK(warm_evaluations < cold_evaluations);
}

TEST_CASE("batch results do not depend on the thread count", "[predict][pursuit]") {
  const Params params = Params::defaults();
  std::mt19937_64 rng(5);
  std::vector<PursuitScenario> scenarios;
  for (int i = 0; i < 500; ++i) scenarios.push_back(randomScenario(rng));
  const auto one = predictBatch(params, scenarios, PredictMode::kBest, SearchMethod::kFast, 1);
  const auto two = predictBatch(params, scenarios, PredictMode::kBest, SearchMethod::kFast, 2);
  REQUIRE(one.size() == scenarios.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    CHECK(one[i].time == two[i].time);  // bitwise: same code path per scenario
    CHECK(one[i].point == two[i].point);
  }
}

TEST_CASE("the trajectory starts at the robot and ends at the point within the limits", "[predict][pursuit]") {
  const Params params = Params::defaults();
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const PursuitScenario sc = randomScenario(rng);
    const PursuitResult r = predictPursuit(params, sc, SearchMethod::kFast);
    const auto samples = robotTrajectory(params, sc, r);
    REQUIRE(samples.size() >= 1);
    CHECK(samples.front().t == 0.0);
    CHECK(Vec2(samples.front().x, samples.front().y).isApprox(sc.robot_pos, 1e-12));
    CHECK(samples.back().t == Approx(r.robot_motion_time).margin(1e-9));
    // Within 0.1 mm and 0.1 mm/s: the axes are synchronised to kSyncTolerance_s.
    CHECK((Vec2(samples.back().x, samples.back().y) - r.point).norm() < 1e-4);
    CHECK((Vec2(samples.back().vx, samples.back().vy) - r.robot_velocity).norm() < 1e-4);
    for (std::size_t k = 1; k < samples.size(); ++k) {
      const Vec2 v(samples[k].vx, samples[k].vy);
      // Over-speed starts brake first; the scenarios start within v_max.
      CHECK(v.norm() <= params.robot.v_max + 1e-9);
      const double dt = samples[k].t - samples[k - 1].t;
      if (dt > 1e-6) {
        const Vec2 dv = v - Vec2(samples[k - 1].vx, samples[k - 1].vy);
        CHECK(dv.norm() / dt <= params.robot.a_max + 1e-6);
      }
    }
  }
}

TEST_CASE("scenarios outside the field or not finite are refused", "[predict][pursuit]") {
  const FieldGeometry field = Params::defaults().field;
  PursuitScenario sc;
  CHECK_NOTHROW(validateScenario(sc, field, ""));
  sc.ball_pos = {6.5, 0};  // within the 0.6 m boundary behind the goal line
  CHECK_NOTHROW(validateScenario(sc, field, ""));
  sc.ball_pos = {6.7, 0};
  CHECK_THROWS_WITH(validateScenario(sc, field, "line 3: "), Catch::StartsWith("line 3: ball_pos: 6.7,0 is outside"));
  sc.ball_pos = {0, 0};
  sc.robot_vel = {std::nan(""), 0};
  CHECK_THROWS_AS(validateScenario(sc, field, ""), InputError);
  CHECK_THROWS_WITH(validateScenario(sc, field, "", ScenarioNames::kOptions), Catch::StartsWith("--robot-vel: "));
}

TEST_CASE("scenarios faster than the speed bound are refused", "[predict][pursuit][bounds]") {
  const FieldGeometry field = Params::defaults().field;
  PursuitScenario sc;
  sc.ball_vel = {12, -16};  // 20 m/s, the bound itself
  sc.robot_vel = {0, 20};
  CHECK_NOTHROW(validateScenario(sc, field, ""));
  sc.ball_vel = {1e200, 0};  // its norm overflows: it used to reach the ball model's SSL_DEMAND
  CHECK_THROWS_WITH(validateScenario(sc, field, "line 1: "),
                    "line 1: ball_vel: 1e+200,0 m/s is faster than 20 m/s (docs/bounds.md)");
  sc.ball_vel = {0, 0};
  sc.robot_vel = {1e160, 0};
  CHECK_THROWS_WITH(validateScenario(sc, field, "", ScenarioNames::kOptions),
                    "--robot-vel: 1e+160,0 m/s is faster than 20 m/s (docs/bounds.md)");
}

TEST_CASE("the pursuit search's steps over the ball's longest path are capped", "[predict][pursuit][bounds]") {
  Params params = Params::defaults();
  CHECK_NOTHROW(validatePredictParams(params, "p"));
  // The longest path: 20 m/s sliding at -3 m/s^2 to 0.64 x 20 = 12.8 m/s (2.4 s), then rolling at
  // -0.26 m/s^2 to rest (49.23 s): 51.63 s, which at 1e-6 s is 5.2e7 steps.
  params.pursuit.dt = 1e-6;
  CHECK_THROWS_WITH(validatePredictParams(params, "--params p.json"),
                    "--params p.json: pursuit.dt: 1e-06 s makes 5.16308e+07 search steps over the ball's longest path "
                    "(51.63 s from 20 m/s to rest), more than the cap of 1e+06 (docs/bounds.md)");
  params.pursuit.dt = 51.63077 / 1e6 * 1.001;  // just within the cap
  CHECK_NOTHROW(validatePredictParams(params, "p"));
}

TEST_CASE("a trajectory longer than its sample cap is refused, not written", "[predict][pursuit][bounds]") {
  // A robot at 20 m/s that brakes at 0.01 m/s^2 needs 2000 s to stop: 200,001 samples at 10 ms.
  Params params = Params::defaults();
  params.robot = RobotParams{3.0, 0.01};
  PursuitScenario sc;
  sc.ball_pos = {0, 0};
  sc.robot_pos = {-1, 0};
  sc.robot_vel = {20, 0};
  const PursuitResult r = predictInterception(params, sc, SearchMethod::kFast);
  REQUIRE(std::isfinite(r.robot_motion_time));
  REQUIRE(r.robot_motion_time > 2000.0);
  CHECK_THROWS_WITH(robotTrajectory(params, sc, r),
                    Catch::StartsWith("--trajectory: the robot's motion of ") &&
                        Catch::EndsWith("more than the cap of 100000 (docs/bounds.md)"));
  CHECK(robotTrajectory(params, sc, r, 0.1).size() > 20000);  // at 0.1 s it fits
}

TEST_CASE("predictions at the corners of the bounds are finite (seeded sweep)", "[predict][pursuit][property][bounds]") {
  // Every combination of the extremes that parameters and scenarios may take: no abort, no NaN.
  std::mt19937_64 rng(propertySeed());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto pick = [&](double lo, double hi) { return unit(rng) < 0.5 ? (unit(rng) < 0.5 ? lo : hi) : lo + (hi - lo) * unit(rng); };
  const int count = propertyCount(60);
  for (int i = 0; i < count; ++i) {
    Params params = Params::defaults();
    params.robot.v_max = pick(kSpeedLimitRange_mps.lo, kSpeedLimitRange_mps.hi);
    params.robot.a_max = pick(kAccelerationRange_mps2.lo, kAccelerationRange_mps2.hi);
    params.ball.acc_slide = pick(kDecelerationRange_mps2.lo, kDecelerationRange_mps2.hi);
    params.ball.acc_roll = pick(kDecelerationRange_mps2.lo, kDecelerationRange_mps2.hi);
    params.ball.k_switch = pick(0, 1);
    const double hx = 0.5 * params.field.length + params.field.boundary_width_goal;
    const double hy = 0.5 * params.field.width + params.field.boundary_width_touch;
    const double angle_b = 2 * kPi * unit(rng), angle_r = 2 * kPi * unit(rng);
    // Just within the speed bound: 20 m/s times a unit vector can round a bit above 20.
    const double top = kMaxSpeed_mps * (1 - 1e-12);
    const double speed_b = pick(0, top), speed_r = pick(0, top);
    PursuitScenario sc;
    sc.ball_pos = {pick(-hx, hx), pick(-hy, hy)};
    sc.robot_pos = {pick(-hx, hx), pick(-hy, hy)};
    sc.ball_vel = speed_b * Vec2(std::cos(angle_b), std::sin(angle_b));
    sc.robot_vel = speed_r * Vec2(std::cos(angle_r), std::sin(angle_r));
    REQUIRE_NOTHROW(validateScenario(sc, params.field, ""));
    if (!([&] {
          try {
            validatePredictParams(params, "p");
            return true;
          } catch (const InputError&) {
            return false;  // a slow ball path at 10 ms steps past the cap: refused, as it should be
          }
        }())) {
      continue;
    }
    for (SearchMethod method : {SearchMethod::kFast, SearchMethod::kScan}) {
      const PursuitResult r = predict(params, sc, PredictMode::kBest, method);
      CAPTURE(i, params.robot.v_max, params.robot.a_max, params.ball.acc_slide, params.ball.acc_roll, sc.ball_pos,
              sc.ball_vel, sc.robot_pos, sc.robot_vel);
      CHECK(std::isfinite(r.time));
      CHECK(r.time >= 0);
      CHECK(allFinite(r.point));
      CHECK(allFinite(r.robot_velocity));
    }
  }
}

}  // namespace ssl
