// Random world states for the possession tests and benchmark: Division A, 11 v 11 (ids 0..10, id 0
// the goalie, on its goal line), the ball anywhere on the field moving at up to 5 m/s (at rest one
// time in five), robots anywhere moving at up to 2 m/s, blue ours.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "ssltool/core/world_state.hpp"

namespace ssl::test {

inline WorldState randomWorldState(std::mt19937_64& rng, int robots_per_team = 11) {
  std::uniform_real_distribution<double> x(-5.8, 5.8), y(-4.3, 4.3), angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> ball_speed(0.0, 5.0), robot_speed(0.0, 2.0), unit(0.0, 1.0);
  WorldState state;
  state.ours = TeamColor::kBlue;
  BallState ball;
  ball.pos = {x(rng), y(rng)};
  const double a = angle(rng), s = unit(rng) < 0.2 ? 0.0 : ball_speed(rng);
  ball.vel = {s * std::cos(a), s * std::sin(a)};
  state.ball = ball;
  for (TeamColor team : {TeamColor::kBlue, TeamColor::kYellow}) {
    for (int id = 0; id < robots_per_team; ++id) {
      RobotState r;
      r.team = team;
      r.id = id;
      r.goalie = id == 0;
      r.pos = r.goalie ? Vec2(team == TeamColor::kBlue ? -5.9 : 5.9, 0.5 * y(rng) / 4.3) : Vec2(x(rng), y(rng));
      const double b = angle(rng), v = robot_speed(rng);
      r.vel = {v * std::cos(b), v * std::sin(b)};
      r.orientation = angle(rng);
      state.robots.push_back(r);
    }
  }
  return state;
}

inline std::vector<WorldState> randomWorldStates(std::size_t n, std::uint64_t seed, int robots_per_team = 11) {
  std::mt19937_64 rng(seed);
  std::vector<WorldState> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(randomWorldState(rng, robots_per_team));
  return out;
}

}  // namespace ssl::test
