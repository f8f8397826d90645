// Random pursuit scenarios for the predict tests and benchmark: Division A, ball anywhere on the
// field moving at up to 5 m/s, robot anywhere moving at up to 2 m/s.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "ssltool/predict/pursuit.hpp"

namespace ssl::test {

inline PursuitScenario randomScenario(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> x(-5.5, 5.5), y(-4.0, 4.0), angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> ball_speed(0.0, 5.0), robot_speed(0.0, 2.0);
  PursuitScenario sc;
  sc.ball_pos = {x(rng), y(rng)};
  const double a = angle(rng), s = ball_speed(rng);
  sc.ball_vel = {s * std::cos(a), s * std::sin(a)};
  sc.robot_pos = {x(rng), y(rng)};
  const double b = angle(rng), r = robot_speed(rng);
  sc.robot_vel = {r * std::cos(b), r * std::sin(b)};
  return sc;
}

inline std::vector<PursuitScenario> randomScenarios(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<PursuitScenario> out(n);
  for (PursuitScenario& sc : out) sc = randomScenario(rng);
  return out;
}

}  // namespace ssl::test
