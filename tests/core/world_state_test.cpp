// Tests of the world state's validation (core/world_state.hpp): what any reader's state must
// satisfy, each bound of core/bounds.hpp named with the key and index.
#include "ssltool/core/world_state.hpp"

#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "ssltool/core/error.hpp"
#include "ssltool/core/field_params.hpp"

namespace ssl {
namespace {

// A ball and two robots, well inside every bound.
WorldState sampleState() {
  WorldState s;
  s.t = 1.7e9;  // Unix time, as ssl-vision stamps frames
  s.ball = BallState{{0.5, -0.2}, {1.0, 2.0}};
  s.robots.push_back(RobotState{TeamColor::kBlue, 1, {1.0, 1.0}, {0.5, 0.0}, 0.3, 2.0, false});
  s.robots.push_back(RobotState{TeamColor::kYellow, 1, {-1.0, 1.0}, {0.0, 0.0}, -3.0, 0.0, false});
  return s;
}

std::string errorOf(const WorldState& s) {
  try {
    validateWorldState(s, divisionField("A"), "s: ");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("a world state within the bounds is taken", "[core][world_state]") {
  WorldState s = sampleState();
  CHECK(errorOf(s) == "(no error)");
  s.ball.reset();
  s.robots[0].pos = {-66.0, 48.0};   // a corner of 10 x Division A and its boundary
  s.robots[0].vel = {0.0, -20.0};    // the speed bound itself
  s.robots[1].angular_velocity = -1000.0;
  s.t = -1e10;
  CHECK(errorOf(s) == "(no error)");
}

TEST_CASE("a world state outside the bounds is refused, naming the key", "[core][world_state]") {
  WorldState s = sampleState();
  s.robots[1].pos = {1e308, 0.0};
  CHECK(errorOf(s) == "s: robots[1].pos: 1e+308,0 m is outside 10 x the field and its boundary (|x| <= 66, "
                      "|y| <= 48 m; docs/bounds.md)");
  s = sampleState();
  s.ball->vel = {0.0, 1e200};
  CHECK(errorOf(s) == "s: ball.vel: 0,1e+200 m/s is faster than 20 m/s (docs/bounds.md)");
  s = sampleState();
  s.ball->pos = {std::nan(""), 0.0};
  CHECK(errorOf(s) == "s: ball.pos: expected finite numbers, got nan,0");
  s = sampleState();
  s.t = 1e11;
  CHECK(errorOf(s) == "s: t: expected at most 1e+10 s, got 100000000000");
  s = sampleState();
  s.robots[0].orientation = 1e7;
  CHECK(errorOf(s) == "s: robots[0].orientation: expected at most 1e+06 rad, got 10000000");
  s = sampleState();
  s.robots[0].angular_velocity = 1001;
  CHECK(errorOf(s) == "s: robots[0].angular_velocity: expected at most 1000 rad/s, got 1001");
}

TEST_CASE("a world state's robots have ids in 0..15, each once a team", "[core][world_state]") {
  WorldState s = sampleState();
  s.robots[1].id = 16;
  CHECK(errorOf(s) == "s: robots[1].id: expected an integer in 0..15, got 16");
  s = sampleState();
  s.robots[1].team = TeamColor::kBlue;
  CHECK(errorOf(s) == "s: robots[1]: blue robot 1 appears twice (also robots[0])");
}

}  // namespace ssl
