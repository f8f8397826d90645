// Tests of the simulator's physics (lib/sim/physics.hpp) against closed forms: the drive's
// trapezoid, the flat ball's two-phase model (model/ball_model.hpp), the chip's ballistic hops
// (model/chip_model.hpp), restitution at a wall and at a robot, robots pushing each other, the
// dribbler over a square, determinism, and the placements it refuses. Expected values come from the
// default parameters (data/params/*.json) and are derived at each check. Box2D works in single
// precision at 10 units per metre, so positions carry errors of micrometres: the tolerances below are
// ten times the largest error measured, or the rule the issue states.
#include "ssltool/sim/physics.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "ssltool/core/angles.hpp"
#include "ssltool/core/error.hpp"
#include "ssltool/model/ball_model.hpp"
#include "ssltool/model/chip_model.hpp"
#include "ssltool/params/params.hpp"
#include "support/property.hpp"

namespace ssl {
namespace {

// Tolerances, with their units.
constexpr double kPositionTolerance_m = 2e-4;    // Box2D's float positions over a few thousand steps
constexpr double kSpeedTolerance_mps = 1e-6;     // the drive's and the ball model's double velocities
constexpr double kHeightTolerance_m = 1e-9;      // z is integrated in double, in closed form per step
constexpr double kMaxOverlap_m = 0.005;          // issue #17: robots never overlap by more than 5 mm
constexpr double kHoldTolerance_m = 0.002;       // a held ball's distance from its spot at the front

struct Scene {
  Params p = Params::defaults();
  PhysicsWorld world{p.sim, p.robot, p.ball, p.field};
};

RobotCommand globalVelocity(const Vec2& v, double omega = 0) {
  RobotCommand c;
  c.frame = RobotCommand::Frame::kGlobal;
  c.velocity = v;
  c.angular_velocity = omega;
  return c;
}

// Where a ball touching robot r's front centre sits, plus a gap [m].
Vec2 frontSpot(const Params& p, const Vec2& robot, double theta, double gap) {
  const double d = p.sim.center_to_dribbler + p.field.ball_radius + gap;
  return robot + d * Vec2(std::cos(theta), std::sin(theta));
}

TEST_CASE("a robot from rest reaches the command in v/a_max along the trapezoid, and brakes in v/brake", "[sim][physics]") {
  Scene s;
  const double v = 2.0, a = s.p.robot.a_max, brake = s.p.sim.brake_acceleration;  // 3.5, 6 m/s²
  s.world.addRobot(TeamColor::kBlue, 0, Vec2(-3, 0), 0);
  RobotCommand c;  // local: forward at v
  c.velocity = Vec2(v, 0);
  s.world.setCommand(TeamColor::kBlue, 0, c);
  const double h = s.p.sim.step;
  const double t_acc = v / a;          // 0.5714 s
  const double cruise_until = 1.5;
  double reached = -1, max_error = 0;
  for (int k = 1; k * h <= cruise_until + 1e-12; ++k) {
    s.world.step(h);
    const double t = k * h;
    const SimRobot r = s.world.robots().front();
    // The trapezoid: x = a t²/2 while accelerating, then v²/(2a) + v (t − v/a).
    const double x = t < t_acc ? 0.5 * a * t * t : 0.5 * v * v / a + v * (t - t_acc);
    // The step that crosses t_acc averages the two phases: its error is below a h²/8.
    const double tol = kPositionTolerance_m + 0.125 * a * h * h;
    CAPTURE(t);
    REQUIRE(r.p_F.x() - -3 == Approx(x).margin(tol));
    max_error = std::max(max_error, std::abs(r.p_F.x() + 3 - x));
    CHECK(std::abs(r.p_F.y()) < kPositionTolerance_m);
    CHECK(std::abs(r.theta) < 1e-9);
    if (std::abs(t - std::round(t_acc / h) * h) > h) {
      CHECK(r.v_F.x() == Approx(std::min(a * t, v)).margin(kSpeedTolerance_mps));
    }
    if (reached < 0 && r.v_F.x() >= v - kSpeedTolerance_mps) reached = t;
  }
  // v is reached in the first step that ends after v/a.
  CHECK(reached >= t_acc);
  CHECK(reached < t_acc + h);
  INFO("largest position error while accelerating and cruising: " << max_error << " m");
  CHECK(max_error < kPositionTolerance_m);

  // Stop: the brake limit applies, v/brake = 0.3333 s and v²/(2 brake) = 0.3333 m.
  const double x0 = s.world.robots().front().p_F.x();
  s.world.setCommand(TeamColor::kBlue, 0, RobotCommand{});
  const double t_brake = v / brake;
  s.world.step(t_brake + 2 * h);
  const SimRobot r = s.world.robots().front();
  CHECK(r.v_F.norm() < kSpeedTolerance_mps);
  CHECK(r.p_F.x() - x0 == Approx(0.5 * v * v / brake).margin(kPositionTolerance_m + 0.125 * brake * h * h));
}

TEST_CASE("a robot turns up to its commanded angular speed in omega/alpha", "[sim][physics]") {
  Scene s;
  const double w = 4.0;  // at sim.angular_acceleration 50 rad/s²: 0.08 s to 4 rad/s
  REQUIRE(s.p.sim.angular_acceleration == 50.0);
  s.world.addRobot(TeamColor::kYellow, 3, Vec2(1, 1), 0);
  s.world.setCommand(TeamColor::kYellow, 3, globalVelocity(Vec2::Zero(), w));
  s.world.step(0.04);  // half-way: ω = alpha t = 2 rad/s, θ = alpha t²/2 = 0.04 rad
  SimRobot r = s.world.robots().front();
  CHECK(r.omega == Approx(2.0).margin(kSpeedTolerance_mps));
  CHECK(r.theta == Approx(0.04).margin(1e-6));
  s.world.step(0.06);  // t = 0.1 s: θ = w²/(2 alpha) + w (t − w/alpha) = 0.16 + 0.08 = 0.24 rad
  r = s.world.robots().front();
  CHECK(r.omega == Approx(w).margin(kSpeedTolerance_mps));
  CHECK(r.theta == Approx(0.24).margin(1e-6));
  CHECK((r.p_F - Vec2(1, 1)).norm() < kPositionTolerance_m);
}

TEST_CASE("a flat kick's distance over time follows the two-phase model until it reaches the wall", "[sim][physics]") {
  Scene s;
  const Vec2 robot(-3, 1);  // y = 1: beside the goal (|y| <= 0.9 is the mouth)
  s.world.addRobot(TeamColor::kYellow, 5, robot, 0);
  const Vec2 start = frontSpot(s.p, robot, 0, 0.002);
  s.world.teleportBall(start, Vec2::Zero());
  RobotCommand c;
  c.kick = KickCommand{5.0, false, std::nullopt};
  s.world.setCommand(TeamColor::kYellow, 5, c);
  // The two-phase model from 5 m/s: slides to k_switch·5 = 3.2 m/s in 0.6 s over 2.46 m, then rolls.
  const BallPhases phases = ballPhases(s.p.ball, 5.0);
  const double wall = 0.5 * s.p.field.length + s.p.field.boundary_width_goal;  // 6.6 m
  const double h = 0.01;
  double max_error = 0;
  int samples = 0;
  for (int k = 1;; ++k) {
    s.world.step(h);
    const SimBall b = s.world.ball();
    if (b.p_F.x() > wall - 0.1) break;  // the last 0.1 m: the wall is near
    const double t = k * h;
    const double expected = ballDistanceAt(phases, s.p.ball, t);
    CAPTURE(t);
    REQUIRE((b.p_F - start).x() == Approx(expected).margin(kPositionTolerance_m));
    CHECK(b.v_F.x() == Approx(ballSpeedAt(phases, s.p.ball, t)).margin(kSpeedTolerance_mps));
    CHECK(std::abs(b.p_F.y() - start.y()) < kPositionTolerance_m);
    max_error = std::max(max_error, std::abs((b.p_F - start).x() - expected));
    ++samples;
  }
  INFO("largest distance error: " << max_error << " m over " << samples << " samples");
  CHECK(samples > 100);  // 9.4 m to the wall at about 4 m/s: over 1.5 s
  CHECK(max_error < kPositionTolerance_m);
  REQUIRE(s.world.lastTouch());
  CHECK(s.world.lastTouch()->team == TeamColor::kYellow);
  CHECK(s.world.lastTouch()->id == 5);
  CHECK(s.world.lastTouch()->t == 0);
}

TEST_CASE("a chip at a given elevation leaves at it; the robot reports the ball at its dribbler and counts its kicks", "[sim][physics]") {
  Scene s;
  const Vec2 robot(-3, 1);
  s.world.addRobot(TeamColor::kYellow, 1, robot, 0);
  s.world.teleportBall(frontSpot(s.p, robot, 0, 0.002), Vec2::Zero());
  s.world.step(0.005);
  CHECK(s.world.robots()[0].ball_at_dribbler);
  CHECK(s.world.robots()[0].chip_kicks == 0);
  RobotCommand c;
  c.kick = KickCommand{4.0, true, 60 * kPi / 180};
  s.world.setCommand(TeamColor::kYellow, 1, c);
  s.world.step(0.005);
  // 4 m/s at 60°: 2 m/s along the heading, 3.4641 m/s up, less g for at most the one step (0.05 m/s).
  const SimBall ball = s.world.ball();
  CHECK(ball.v_F.x() == Approx(2.0).margin(1e-3));
  CHECK(ball.vz == Approx(4.0 * std::sin(60 * kPi / 180)).margin(0.05));
  CHECK(ball.vz < 4.0 * std::sin(60 * kPi / 180) + 1e-9);
  CHECK(s.world.robots()[0].chip_kicks == 1);
  CHECK(s.world.robots()[0].flat_kicks == 0);
  CHECK_FALSE(s.world.robots()[0].ball_at_dribbler);  // airborne
  c.kick = KickCommand{4.0, true, kPi / 2};
  CHECK_THROWS_AS(s.world.setCommand(TeamColor::kYellow, 1, c), InputError);  // straight up is no chip
}

// One hop of a chip: from time t0 at x0 with horizontal speed vx and vertical speed vz (upwards).
struct Hop {
  double t0, x0, vx, vz;
  double duration() const { return 2 * vz / kGravity_mps2; }
};

TEST_CASE("a chip lands at the ballistic distance, its hops follow the hop model, and it flies over a robot", "[sim][physics]") {
  Scene s;
  const Vec2 robot(-3, 1);
  s.world.addRobot(TeamColor::kYellow, 1, robot, 0);
  // A robot in the path, 0.8 m on: the ball is above 0.15 m from 0.17 m to 1.46 m (z(t) > 0.15).
  s.world.addRobot(TeamColor::kBlue, 2, robot + Vec2(0.8, 0), kPi);
  const Vec2 start = frontSpot(s.p, robot, 0, 0.002);
  s.world.teleportBall(start, Vec2::Zero());
  RobotCommand c;
  c.kick = KickCommand{4.0, true, std::nullopt};
  s.world.setCommand(TeamColor::kYellow, 1, c);
  // The hops, by hand: 4 m/s at 45° is 2.8284 m/s each way; touchdown after 2 vz/g = 0.5767 s at
  // 1.6310 m. Then vz × 0.47 and vx × 0.8 (first hop), vx × 0.85 (later), while the apex vz²/2g is at
  // least 0.01 m: hops 2 (apex 0.090 m) and 3 (0.0199 m); the fourth (0.0044 m) ends the flight.
  const ChipBallDamping d = s.p.sim.chipDamping();
  const double v0 = 4.0 * std::cos(s.p.sim.chip_angle);
  std::vector<Hop> hops = {{0, 0, v0, 4.0 * std::sin(s.p.sim.chip_angle)}};
  for (int i = 0; i < 3; ++i) {
    const Hop& last = hops.back();
    const double vz = d.z * last.vz, vx = (i == 0 ? d.xy_first_hop : d.xy_other_hops) * last.vx;
    hops.push_back({last.t0 + last.duration(), last.x0 + last.vx * last.duration(), vx, vz});
  }
  REQUIRE(chipApexHeight(hops[2].vz) > s.p.sim.min_hop_height);
  REQUIRE(chipApexHeight(hops[3].vz) < s.p.sim.min_hop_height);
  CHECK(hops[1].x0 == Approx(1.6310).margin(1e-4));
  // After the flight the ball rolls (two-phase model in its rolling phase) from hops[3]'s vx.
  const double t_land = hops[3].t0, x_land = hops[3].x0, v_land = hops[3].vx;
  const double a_roll = -s.p.ball.acc_roll;
  const double h = 0.001;
  double max_error = 0;
  bool over_robot = false;
  for (int k = 1; k * h < t_land + 2.0; ++k) {
    s.world.step(h);
    const double t = k * h;
    double x = 0, z = 0;
    if (t < t_land) {
      int i = 0;
      while (i + 1 < 3 && t >= hops[i + 1].t0) ++i;
      const double u = t - hops[i].t0;
      x = hops[i].x0 + hops[i].vx * u;
      z = hops[i].vz * u - 0.5 * kGravity_mps2 * u * u;
    } else {
      const double u = t - t_land;
      x = x_land + v_land * u - 0.5 * a_roll * u * u;
    }
    const SimBall b = s.world.ball();
    CAPTURE(t);
    REQUIRE((b.p_F - start).x() == Approx(x).margin(kPositionTolerance_m));
    REQUIRE(b.z == Approx(z).margin(kHeightTolerance_m));
    max_error = std::max(max_error, std::abs((b.p_F - start).x() - x));
    if (std::abs(b.p_F.x() - (robot.x() + 0.8)) < s.p.field.robot_radius) over_robot = true;
  }
  INFO("largest distance error: " << max_error << " m");
  CHECK(max_error < kPositionTolerance_m);
  CHECK(over_robot);
  CHECK(s.world.lastTouch()->team == TeamColor::kYellow);  // the robot it flew over never touched it
}

TEST_CASE("two robots driven into each other never overlap by more than 5 mm", "[sim][physics]") {
  Scene s;
  // Both face +y, so that they meet on their round sides: their centres stay 2 r apart.
  // At v_max (3 m/s) each: 6 m/s closing, 3 cm a step, which continuous collision must catch.
  s.world.addRobot(TeamColor::kYellow, 0, Vec2(-1.5, 0), 0.5 * kPi);
  s.world.addRobot(TeamColor::kBlue, 0, Vec2(1.5, 0), 0.5 * kPi);
  s.world.setCommand(TeamColor::kYellow, 0, globalVelocity(Vec2(3, 0)));
  s.world.setCommand(TeamColor::kBlue, 0, globalVelocity(Vec2(-3, 0)));
  const double r = s.p.field.robot_radius;
  double closest = 1e9;
  for (int k = 0; k < 400; ++k) {  // 2 s: they meet after about 0.9 s and push for the rest
    s.world.step(s.p.sim.step);
    const auto robots = s.world.robots();
    closest = std::min(closest, (robots[0].p_F - robots[1].p_F).norm());
  }
  INFO("closest centres: " << closest << " m, overlap " << 2 * r - closest << " m");
  CHECK(closest > 2 * r - kMaxOverlap_m);
  CHECK(closest < 2 * r + 0.01);  // they did meet
}

TEST_CASE("a ball at 3 m/s into a wall comes back with the wall's restitution", "[sim][physics]") {
  Scene s;
  const double wall = 0.5 * s.p.field.length + s.p.field.boundary_width_goal;  // 6.6 m
  const double rb = s.p.field.ball_radius;
  s.world.teleportBall(Vec2(wall - 0.5, 2.0), Vec2(3, 0));
  // Speed at the wall: the two-phase model from 3 m/s after 0.5 m − r_ball (still sliding).
  const BallPhases phases = ballPhases(s.p.ball, 3.0);
  const double v_in = ballSpeedAt(phases, s.p.ball, ballTimeToTravel(phases, s.p.ball, 0.5 - rb));  // 2.6364 m/s
  const double h = 0.0005;
  double before = 3, after = 0;
  for (int k = 0; k < 1000; ++k) {
    const double vx = s.world.ball().v_F.x();
    s.world.step(h);
    if (s.world.ball().v_F.x() < 0) {
      before = vx;
      after = -s.world.ball().v_F.x();
      break;
    }
  }
  // Within one step: the model's change over h is 3 m/s² × 0.5 ms = 1.5 mm/s.
  CHECK(before == Approx(v_in).margin(0.01));
  CHECK(after / before == Approx(s.p.sim.ball_wall_restitution).margin(0.01));
}

TEST_CASE("a ball at 3 m/s into a standing robot comes back with the restitution and momentum", "[sim][physics]") {
  Scene s;
  s.world.addRobot(TeamColor::kBlue, 4, Vec2(0, 0), kPi);  // facing the ball: a central hit on the flat front
  s.world.teleportBall(Vec2(-0.3, 0), Vec2(3, 0));
  const double h = 0.0005;
  double before = 3, after = 0;
  for (int k = 0; k < 1000; ++k) {
    const double vx = s.world.ball().v_F.x();
    s.world.step(h);
    if (s.world.ball().v_F.x() < 0) {
      before = vx;
      after = s.world.ball().v_F.x();
      break;
    }
  }
  // A central impact of m_b on the free robot m_r at rest: v' = v (m_b − e m_r)/(m_b + m_r).
  const double mb = s.p.sim.ball_mass, mr = s.p.sim.robot_mass, e = s.p.sim.ball_robot_restitution;
  CHECK(after == Approx(before * (mb - e * mr) / (mb + mr)).margin(0.01));
  REQUIRE(s.world.lastTouch());
  CHECK(s.world.lastTouch()->id == 4);
}

TEST_CASE("a dribbled ball stays at the front while the robot drives a 1 m square at 1 m/s", "[sim][physics]") {
  Scene s;
  s.world.addRobot(TeamColor::kBlue, 7, Vec2(0, 0), 0);
  s.world.teleportBall(frontSpot(s.p, Vec2(0, 0), 0, 0.001), Vec2::Zero());
  const std::vector<Vec2> legs = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  double worst = 0;
  int held = 0, steps = 0;
  for (const Vec2& leg : legs) {
    RobotCommand c = globalVelocity(leg);
    c.dribbler = true;
    s.world.setCommand(TeamColor::kBlue, 7, c);
    for (int k = 0; k < 200; ++k) {  // 1 s a leg
      s.world.step(s.p.sim.step);
      const SimRobot r = s.world.robots().front();
      const SimBall b = s.world.ball();
      const Vec2 spot = frontSpot(s.p, r.p_F, r.theta, 0);
      worst = std::max(worst, (b.p_F - spot).norm());
      held += r.holds_ball ? 1 : 0;
      ++steps;
    }
  }
  INFO("largest distance from the front spot: " << worst << " m");
  CHECK(held == steps);
  CHECK(worst < kHoldTolerance_m);
  // The robot came round: the legs of 1 s minus what acceleration and braking cost, back near the start.
  CHECK(s.world.robots().front().p_F.norm() < 0.2);
  // Released by the dribbler off: the ball keeps the front's velocity and rolls away.
  s.world.setCommand(TeamColor::kBlue, 7, globalVelocity(Vec2::Zero()));
  s.world.step(s.p.sim.step);
  CHECK_FALSE(s.world.robots().front().holds_ball);
}

TEST_CASE("a spin beyond the release acceleration throws the held ball off", "[sim][physics]") {
  Scene s;
  s.world.addRobot(TeamColor::kBlue, 7, Vec2(0, 0), 0);
  s.world.teleportBall(frontSpot(s.p, Vec2(0, 0), 0, 0.001), Vec2::Zero());
  RobotCommand c = globalVelocity(Vec2::Zero(), 10.0);
  c.dribbler = true;
  s.world.setCommand(TeamColor::kBlue, 7, c);
  s.world.step(0.005);
  CHECK(s.world.robots().front().holds_ball);
  // At ω the centripetal acceleration of the ball's spot is ω² (d + r_b) = ω² 0.0965 m: above 8 m/s²
  // from ω = 9.1 rad/s, reached after 0.18 s at 50 rad/s².
  s.world.step(0.3);
  CHECK_FALSE(s.world.robots().front().holds_ball);
}

std::string snapshot(const PhysicsWorld& world) {
  std::string bytes;
  const auto put = [&](double v) { bytes.append(reinterpret_cast<const char*>(&v), sizeof v); };
  const SimBall b = world.ball();
  put(b.p_F.x()), put(b.p_F.y()), put(b.v_F.x()), put(b.v_F.y()), put(b.z), put(b.vz);
  for (const SimRobot& r : world.robots()) {
    put(r.p_F.x()), put(r.p_F.y()), put(r.v_F.x()), put(r.v_F.y()), put(r.theta), put(r.omega);
  }
  return bytes;
}

std::string runScene() {
  Scene s;
  for (int i = 0; i < 6; ++i) {
    s.world.addRobot(i % 2 ? TeamColor::kBlue : TeamColor::kYellow, i, Vec2(-2.5 + i, 0.5 * (i % 3)), 0.3 * i);
  }
  s.world.teleportBall(Vec2(-0.4, 0.2), Vec2(2, 0.3));
  std::string all;
  for (int k = 0; k < 600; ++k) {
    if (k % 50 == 0) {
      for (int i = 0; i < 6; ++i) {
        RobotCommand c;
        c.velocity = Vec2(std::cos(0.1 * k + i), std::sin(0.07 * k - i)) * 2.0;
        c.angular_velocity = std::sin(0.05 * k + i) * 3.0;
        c.kick = KickCommand{4.0, i % 2 == 0, std::nullopt};
        c.dribbler = i == 3;
        s.world.setCommand(i % 2 ? TeamColor::kBlue : TeamColor::kYellow, i, c);
      }
    }
    s.world.step(1.0 / 75);
    all += snapshot(s.world);
  }
  return all;
}

// How deep robot a's outline (a circle of radius r cut by the flat front at `front` from the centre)
// reaches into robot b's: the deepest of 96 points along a's outline, each as deep as it is inside
// b's circle and behind b's front [m]; ≤ 0 when they do not overlap.
double outlineOverlap(const SimRobot& a, const SimRobot& b, double r, double front) {
  const double alpha = std::acos(front / r);  // the front's half angle
  double deepest = -1e9;
  for (int k = 0; k < 96; ++k) {
    Vec2 q_A;
    if (k < 16) {
      q_A = Vec2(front, r * std::sin(alpha) * (k / 7.5 - 1.0));  // along the flat front
    } else {
      const double angle = alpha + (2 * kPi - 2 * alpha) * (k - 16) / 79.0;
      q_A = r * Vec2(std::cos(angle), std::sin(angle));
    }
    const Vec2 p_F = a.p_F + Vec2(std::cos(a.theta) * q_A.x() - std::sin(a.theta) * q_A.y(),
                                  std::sin(a.theta) * q_A.x() + std::cos(a.theta) * q_A.y());
    const Vec2 d = p_F - b.p_F;
    const Vec2 q_B(std::cos(b.theta) * d.x() + std::sin(b.theta) * d.y(),
                   -std::sin(b.theta) * d.x() + std::cos(b.theta) * d.y());
    deepest = std::max(deepest, std::min(r - q_B.norm(), front - q_B.x()));
  }
  return deepest;
}

TEST_CASE("a crowd driving at random never overlaps and stays inside the walls", "[sim][physics][property]") {
  // 8 robots on a 3 m x 3 m patch by a goal, each driving at up to v_max towards random points and
  // spinning, the ball kicked about among them: contacts, and steps in which nothing touches (which
  // run without Box2D: physics.cpp, mayTouch) between them. Robots that meet front to front have centres 2 x center_to_dribbler
  // apart: the overlap is measured on the outlines.
  Scene s;
  std::mt19937_64 rng(test::propertySeed(3));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = s.p.field.robot_radius;
  for (int i = 0; i < 8; ++i) {
    const Vec2 p(3.0 + 0.8 * (i % 4), -0.9 + 1.2 * (i / 4));
    s.world.addRobot(i % 2 == 0 ? TeamColor::kYellow : TeamColor::kBlue, i / 2, p, 2 * kPi * unit(rng));
  }
  s.world.teleportBall(Vec2(3.4, 0.0), Vec2(2.0, 1.0));
  const double wall_x = 0.5 * s.p.field.length + s.p.field.boundary_width_goal;
  const double wall_y = 0.5 * s.p.field.width + s.p.field.boundary_width_touch;
  double worst_overlap = -1, worst_outside = -1;
  const int frames = static_cast<int>(test::propertyCount(20) * 75);  // 20 s at 75 Hz
  for (int f = 0; f < frames; ++f) {
    if (f % 30 == 0) {
      for (int i = 0; i < 8; ++i) {
        const Vec2 goal(3.0 + 3.5 * unit(rng), -1.5 + 3.0 * unit(rng));
        const Vec2 from = s.world.robots()[static_cast<std::size_t>(i)].p_F;
        RobotCommand c = globalVelocity((goal - from).normalized() * (s.p.robot.v_max * unit(rng)),
                                        6.0 * (unit(rng) - 0.5));
        if (unit(rng) < 0.3) c.kick = KickCommand{6.0 * unit(rng), unit(rng) < 0.3, std::nullopt};
        c.dribbler = unit(rng) < 0.3;
        s.world.setCommand(i % 2 == 0 ? TeamColor::kYellow : TeamColor::kBlue, i / 2, c);
      }
    }
    s.world.step(1.0 / 75);
    const std::vector<SimRobot> robots = s.world.robots();
    for (std::size_t a = 0; a < robots.size(); ++a) {
      const Vec2& p = robots[a].p_F;
      worst_outside = std::max({worst_outside, std::abs(p.x()) + r - wall_x, std::abs(p.y()) + r - wall_y});
      for (std::size_t b = a + 1; b < robots.size(); ++b) {
        const double front = s.p.sim.center_to_dribbler;
        worst_overlap = std::max({worst_overlap, outlineOverlap(robots[a], robots[b], r, front),
                                  outlineOverlap(robots[b], robots[a], r, front)});
      }
    }
    const SimBall ball = s.world.ball();
    REQUIRE(std::isfinite(ball.p_F.x()));
    worst_outside = std::max({worst_outside, std::abs(ball.p_F.x()) + s.p.field.ball_radius - wall_x,
                              std::abs(ball.p_F.y()) + s.p.field.ball_radius - wall_y});
  }
  INFO("worst overlap " << worst_overlap << " m, worst reach beyond a wall " << worst_outside << " m");
  CHECK(worst_overlap < kMaxOverlap_m);
  CHECK(worst_overlap > 0);  // they did push each other: overlap within Box2D's slop
  CHECK(worst_outside < kMaxOverlap_m);
}

TEST_CASE("the same calls give byte-identical states", "[sim][physics]") {
  const std::string a = runScene(), b = runScene();
  CHECK(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), a.size()) == 0);
}

TEST_CASE("bad placements and commands are refused", "[sim][physics]") {
  Scene s;
  s.world.addRobot(TeamColor::kBlue, 0, Vec2(0, 0), 0);
  // Overlap: centres closer than 2 r = 0.18 m.
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kYellow, 0, Vec2(0.17, 0), 0), InputError);
  CHECK_NOTHROW(s.world.addRobot(TeamColor::kYellow, 0, Vec2(0.19, 0), 0));
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kBlue, 0, Vec2(2, 2), 0), InputError);   // the same id twice
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kBlue, 16, Vec2(2, 2), 0), InputError);  // beyond kMaxRobotId
  // The walls are at 6.6 m and 4.8 m: a robot's centre must be 0.09 m inside.
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kBlue, 1, Vec2(6.55, 0.0 + 2), 0), InputError);
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kBlue, 1, Vec2(0, -4.75), 0), InputError);
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kBlue, 1, Vec2(6.1, 0.9), 0), InputError);  // on a goal's side wall
  CHECK_THROWS_AS(s.world.addRobot(TeamColor::kBlue, 1, Vec2(NAN, 0), 0), InputError);
  CHECK_THROWS_AS(s.world.teleportBall(Vec2(7, 0), Vec2::Zero()), InputError);
  CHECK_THROWS_AS(s.world.teleportBall(Vec2(0, 1), Vec2::Zero(), -0.1), InputError);
  CHECK_THROWS_AS(s.world.setCommand(TeamColor::kBlue, 9, RobotCommand{}), InputError);
  RobotCommand c;
  c.kick = KickCommand{-1, false, std::nullopt};
  CHECK_THROWS_AS(s.world.setCommand(TeamColor::kBlue, 0, c), InputError);
  CHECK_THROWS_AS(s.world.removeRobot(TeamColor::kBlue, 9), InputError);
  s.world.removeRobot(TeamColor::kBlue, 0);
  CHECK(s.world.robots().size() == 1);
  // The sections must agree: a brake below a_max is refused.
  Params p = Params::defaults();
  p.sim.brake_acceleration = 0.5 * p.robot.a_max;
  CHECK_THROWS_AS(PhysicsWorld(p.sim, p.robot, p.ball, p.field), InputError);
}

}  // namespace
}  // namespace ssl
