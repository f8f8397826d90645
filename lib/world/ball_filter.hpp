// The Kalman filter of one ball track: position and velocity in the field frame F, predicted with
// the two-phase straight ball model (model/ball_model.hpp), and reset on kicks and collisions.
//
// Prediction: the ball decelerates along its velocity, by |acc_slide| while it slides and by
// |acc_roll| once it rolls, and stops. A track starts rolling (a ball first seen is at rest or has
// rolled for a while); after a kick it slides until its speed has fallen to k_switch × the kick
// speed, which it estimates as |v| + |acc_slide|·(time since the kick) while sliding. The
// deceleration enters as a known input; the covariance follows the constant-velocity model with
// white acceleration noise q = ball_accel_noise² (x and y share it, cv_covariance.hpp).
//
// Kicks and collisions: a detection whose normalized innovation squared (NIS) exceeds
// ball_kick_nis is held back as a suspected kick. When the next detection also misses the
// prediction, and lies within the gate of the held one, the filter restarts at the held detection
// (zero velocity, prior velocity noise ball_init_vel_noise, sliding) and takes the new one; when it
// fits the prediction, the held one was an outlier and is forgotten. A kick thus costs one frame.
//
// Units: m, m/s, s (the tracker's time base). Not modelled: chips (heights), spin, the field walls.
#pragma once

#include <optional>

#include "ssltool/core/vec2.hpp"
#include "ssltool/core/world_state.hpp"
#include "ssltool/model/ball_params.hpp"
#include "ssltool/world/cv_covariance.hpp"
#include "ssltool/world/tracker_params.hpp"

namespace ssl {

class BallFilter {
 public:
  /// What a detection did to the filter.
  enum class Outcome {
    kUpdated,        ///< a normal Kalman update
    kKickSuspected,  ///< held back: it misses the prediction (kick, collision or outlier)
    kKickReset,      ///< a kick or collision confirmed: the filter restarted
  };

  BallFilter() = default;

  /// A fresh track at its first detection: at rest, rolling. @pre params validated.
  BallFilter(const TrackerParams& params, double t, const Vec2& p_FB);

  /// Takes a detection captured at `t` (later than the state, or up to max_frame_lag before it).
  /// @pre params validated; model validated (acc_slide, acc_roll < 0, k_switch in [0, 1]).
  Outcome update(const TrackerParams& params, const BallParams& model, double t, const Vec2& p_FB);

  /// The position predicted to `t` [m] (the two-phase model forward; linear backward).
  Vec2 predictedPosition(const BallParams& model, double t) const;

  /// The state predicted to `t` (as predictedPosition).
  BallState stateAt(const BallParams& model, double t) const;

  /// The association gate of this track for a detection at `t` [m]: ball_gate grown by
  /// ball_gate_speed per second since the last detection, at most ball_gate_max.
  double gateRadius(const TrackerParams& params, double t) const;

  double time() const { return t_; }               ///< time of the state [s]
  double lastSeen() const { return t_seen_; }      ///< time of the newest detection taken [s]
  bool sliding() const { return state_.sliding; }  ///< in the sliding phase after a kick
  bool kickPending() const { return pending_.has_value(); }

 private:
  struct Motion {
    Vec2 p_FB = Vec2::Zero();
    Vec2 v_FB = Vec2::Zero();
    bool sliding = false;
  };
  struct Held {
    double t = 0;
    Vec2 p_FB = Vec2::Zero();
  };

  Motion advanced(const BallParams& model, double dt) const;
  void kalmanUpdate(const TrackerParams& params, const BallParams& model, double t, const Vec2& p_FB);
  void restart(const TrackerParams& params, double t, const Vec2& p_FB, bool sliding);

  double t_ = 0;
  double t_seen_ = 0;
  Motion state_;
  double kick_speed_ = 0;  // estimated speed at the kick while sliding [m/s]
  double t_kick_ = 0;      // time of the last restart [s]
  CvCovariance cov_;
  std::optional<Held> pending_;
};

}  // namespace ssl
