#include "ssltool/sim/wheel_kinematics.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace ssl {
namespace {

/// The wheels' angles φ_k in WheelSpeeds' order.
std::array<double, 4> wheelAngles(const SimParams& sim) {
  return {-sim.wheel_front_angle, -sim.wheel_back_angle, sim.wheel_back_angle, sim.wheel_front_angle};
}

/// J with s = J · (v_forward, v_left, ω).
Eigen::Matrix<double, 4, 3> jacobian(const SimParams& sim) {
  Eigen::Matrix<double, 4, 3> j;
  const std::array<double, 4> phi = wheelAngles(sim);
  for (int k = 0; k < 4; ++k) j.row(k) << -std::sin(phi[k]), std::cos(phi[k]), sim.wheel_distance;
  return j;
}

}  // namespace

WheelSpeeds wheelSpeedsOf(const SimParams& sim, const LocalVelocity& v) {
  const Eigen::Vector4d s = jacobian(sim) * Eigen::Vector3d(v.v_R.x(), v.v_R.y(), v.omega);
  return {s(0), s(1), s(2), s(3)};
}

LocalVelocity localVelocityOf(const SimParams& sim, const WheelSpeeds& wheels) {
  const Eigen::Matrix<double, 4, 3> j = jacobian(sim);
  // The normal equations: JᵀJ is 3 × 3 and invertible for any geometry the params allow (the
  // wheels at four distinct angles: front in (0, π/2), back in [π/2, π); d > 0).
  const Eigen::Vector3d v = (j.transpose() * j).ldlt().solve(j.transpose() * Eigen::Vector4d(wheels.data()));
  return {Vec2(v(0), v(1)), v(2)};
}

WheelSpeeds wheelSpeedsOfGrSim(const SimParams& sim, const std::array<double, 4>& w) {
  const double r = sim.wheel_radius;
  return {w[3] * r, w[2] * r, w[1] * r, w[0] * r};
}

}  // namespace ssl
