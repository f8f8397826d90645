// The Kalman filter of one robot: position and velocity (constant-velocity model, x and y sharing
// one covariance), orientation and angular velocity (constant angular velocity), field frame F.
//
// Units: m, m/s, rad, rad/s; times in the tracker's time base (the cameras' t_capture) [s]. The
// orientation state is kept wrapped to (−π, π]; every innovation is the signed smallest rotation
// (angleDifference), so an orientation crossing ±π moves the estimate by the small step it is, never
// by 2π. Measurements may arrive up to the tracker's max_frame_lag late (cv_covariance.hpp).
// Not modelled: the robot's acceleration limits, wheel slip, collisions (the process noise covers them).
#pragma once

#include <cstdint>
#include <optional>

#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/world/cv_covariance.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

class RobotFilter {
 public:
  RobotFilter() = default;

  /// A fresh filter at the first detection: the position (and orientation, when known) measured,
  /// zero velocities with the prior noise of `params`. @pre params validated (validateParams).
  RobotFilter(const TrackerParams& params, double t, const Vec2& p_FR, std::optional<double> theta_FR);

  /// Takes a detection captured at `t`: predicts to `t` first when `t` is later than the state, else
  /// applies it as a late measurement. Without an orientation only the position is updated.
  /// @pre t ≥ time() − params.max_frame_lag (the tracker drops older ones).
  void update(const TrackerParams& params, double t, const Vec2& p_FR, std::optional<double> theta_FR);

  /// The position predicted to `t` (constant velocity; `t` may be before time()) [m].
  Vec2 predictedPosition(double t) const { return p_FR_ + v_FR_ * (t - t_); }

  /// The state predicted to `t` (constant velocity and angular velocity), orientation wrapped.
  RobotState stateAt(double t) const;

  double time() const { return t_; }                        ///< time of the state [s]
  bool hasOrientation() const { return has_orientation_; }  ///< an orientation was ever measured

 private:
  double t_ = 0;
  Vec2 p_FR_ = Vec2::Zero();
  Vec2 v_FR_ = Vec2::Zero();
  double theta_FR_ = 0;  // wrapped to (−π, π]
  double omega_ = 0;     // [rad/s]
  CvCovariance pos_cov_;
  CvCovariance angle_cov_;
  bool has_orientation_ = false;
};

}  // namespace ssl
