// The wheel kinematics (sim/wheel_kinematics.hpp) against their closed forms: a pure rotation turns
// every wheel at d·ω; driving forward turns the front wheels at ∓sin(front) and the back ones at
// ∓sin(back) (front right and back right positive: their tangents point forward); the least-squares
// inverse gives back any velocity exactly; grSim's wheel order and radius.
#include "ssltool/sim/wheel_kinematics.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "ssltool/params/params.hpp"

namespace ssl {
namespace {

constexpr double kExact = 1e-12;  // a few roundings of values of order 1

TEST_CASE("wheel speeds of a rotation, a forward drive and a sideways drive follow the closed forms", "[sim][wheels]") {
  const SimParams sim = Params::defaults().sim;
  const double d = sim.wheel_distance;
  const WheelSpeeds spin = wheelSpeedsOf(sim, {Vec2::Zero(), 2.0});
  for (double s : spin) CHECK(s == Approx(2.0 * d).margin(kExact));

  // Forward at 1 m/s: s = −sin φ · 1, φ = (−front, −back, +back, +front).
  const WheelSpeeds forward = wheelSpeedsOf(sim, {Vec2(1, 0), 0});
  CHECK(forward[0] == Approx(std::sin(sim.wheel_front_angle)).margin(kExact));
  CHECK(forward[1] == Approx(std::sin(sim.wheel_back_angle)).margin(kExact));
  CHECK(forward[2] == Approx(-std::sin(sim.wheel_back_angle)).margin(kExact));
  CHECK(forward[3] == Approx(-std::sin(sim.wheel_front_angle)).margin(kExact));
  // Left at 1 m/s: s = cos φ.
  const WheelSpeeds left = wheelSpeedsOf(sim, {Vec2(0, 1), 0});
  CHECK(left[0] == Approx(std::cos(sim.wheel_front_angle)).margin(kExact));
  CHECK(left[1] == Approx(std::cos(sim.wheel_back_angle)).margin(kExact));
  CHECK(left[2] == Approx(std::cos(sim.wheel_back_angle)).margin(kExact));
  CHECK(left[3] == Approx(std::cos(sim.wheel_front_angle)).margin(kExact));
}

TEST_CASE("the least-squares inverse gives back every velocity, and the projection for wheels no velocity gives", "[sim][wheels]") {
  const SimParams sim = Params::defaults().sim;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 1000; ++i) {
    const LocalVelocity v{Vec2(u(rng), u(rng)), 3 * u(rng)};
    const LocalVelocity back = localVelocityOf(sim, wheelSpeedsOf(sim, v));
    CHECK(back.v_R.x() == Approx(v.v_R.x()).margin(1e-9));
    CHECK(back.v_R.y() == Approx(v.v_R.y()).margin(1e-9));
    CHECK(back.omega == Approx(v.omega).margin(1e-9));
  }
  // One wheel turning alone: no velocity gives it. The fit is the projection: its residual r is
  // orthogonal to every velocity's wheel speeds (the normal equations, Jᵀr = 0), and not zero.
  const WheelSpeeds alone{1, 0, 0, 0};
  const WheelSpeeds fit = wheelSpeedsOf(sim, localVelocityOf(sim, alone));
  WheelSpeeds r{};
  for (int k = 0; k < 4; ++k) r[k] = alone[k] - fit[k];
  for (const LocalVelocity& e : {LocalVelocity{Vec2(1, 0), 0}, LocalVelocity{Vec2(0, 1), 0}, LocalVelocity{Vec2::Zero(), 1}}) {
    const WheelSpeeds j = wheelSpeedsOf(sim, e);
    CHECK(r[0] * j[0] + r[1] * j[1] + r[2] * j[2] + r[3] * j[3] == Approx(0).margin(1e-12));
  }
  CHECK(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3] > 0.01);
}

TEST_CASE("grSim's wheel1..4 (60, 135, 225, 300 degrees) times its wheel radius are front left .. front right", "[sim][wheels]") {
  const SimParams sim = Params::defaults().sim;
  const WheelSpeeds w = wheelSpeedsOfGrSim(sim, {1, 2, 3, 4});
  CHECK(w[0] == Approx(4 * sim.wheel_radius));  // front right = wheel4 (300°)
  CHECK(w[1] == Approx(3 * sim.wheel_radius));  // back right = wheel3 (225°)
  CHECK(w[2] == Approx(2 * sim.wheel_radius));  // back left = wheel2 (135°)
  CHECK(w[3] == Approx(1 * sim.wheel_radius));  // front left = wheel1 (60°)
}

}  // namespace
}  // namespace ssl
