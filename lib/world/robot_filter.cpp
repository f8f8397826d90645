#include "ssltool/world/robot_filter.hpp"

#include "ssltool/core/angles.hpp"

namespace ssl {
namespace {

double square(double x) { return x * x; }

}  // namespace

RobotFilter::RobotFilter(const TrackerParams& params, double t, const Vec2& p_FR, std::optional<double> theta_FR)
    : t_(t),
      p_FR_(p_FR),
      pos_cov_(CvCovariance::initial(square(params.robot_pos_noise), square(params.robot_init_vel_noise))),
      angle_cov_(CvCovariance::initial(square(params.robot_angle_noise), square(params.robot_init_angvel_noise))) {
  if (theta_FR) {
    theta_FR_ = wrapAngle(*theta_FR);
    has_orientation_ = true;
  }
}

void RobotFilter::update(const TrackerParams& params, double t, const Vec2& p_FR, std::optional<double> theta_FR) {
  const double q_pos = square(params.robot_accel_noise);
  const double q_angle = square(params.robot_angular_accel_noise);
  if (t > t_) {
    const double dt = t - t_;
    p_FR_ += v_FR_ * dt;
    theta_FR_ = wrapAngle(theta_FR_ + omega_ * dt);
    pos_cov_.predict(dt, q_pos);
    angle_cov_.predict(dt, q_angle);
    t_ = t;
  }
  const double tau = t - t_;  // ≤ 0: 0 for an in-order detection, negative for a late one

  const CvGain g = pos_cov_.gain(tau, square(params.robot_pos_noise), q_pos);
  const Vec2 innovation = p_FR - (p_FR_ + v_FR_ * tau);
  for (int axis = 0; axis < 2; ++axis) applyInnovation(g, innovation[axis], p_FR_[axis], v_FR_[axis]);
  pos_cov_.apply(g);

  if (!theta_FR) return;
  if (!has_orientation_) {
    // The first orientation of a track seen so far without one: start the angle filter here.
    theta_FR_ = wrapAngle(*theta_FR);
    omega_ = 0;
    angle_cov_ = CvCovariance::initial(square(params.robot_angle_noise), square(params.robot_init_angvel_noise));
    has_orientation_ = true;
    return;
  }
  const CvGain ga = angle_cov_.gain(tau, square(params.robot_angle_noise), q_angle);
  const double angle_innovation = angleDifference(*theta_FR, theta_FR_ + omega_ * tau);
  applyInnovation(ga, angle_innovation, theta_FR_, omega_);
  theta_FR_ = wrapAngle(theta_FR_);
  angle_cov_.apply(ga);
}

RobotState RobotFilter::stateAt(double t) const {
  RobotState s;
  const double dt = t - t_;
  s.pos = p_FR_ + v_FR_ * dt;
  s.vel = v_FR_;
  s.orientation = wrapAngle(theta_FR_ + omega_ * dt);
  s.angular_velocity = omega_;
  return s;
}

}  // namespace ssl
