#include "ssltool/world/ball_filter.hpp"

#include <algorithm>
#include <cmath>

#include "ssltool/model/ball_model.hpp"

namespace ssl {
namespace {

double square(double x) { return x * x; }

}  // namespace

BallFilter::BallFilter(const TrackerParams& params, double t, const Vec2& p_FB) : t_(t), t_seen_(t) {
  restart(params, t, p_FB, /*sliding=*/false);
}

void BallFilter::restart(const TrackerParams& params, double t, const Vec2& p_FB, bool sliding) {
  t_ = t;
  state_ = Motion{p_FB, Vec2::Zero(), sliding};
  kick_speed_ = 0;
  t_kick_ = t;
  cov_ = CvCovariance::initial(square(params.ball_pos_noise), square(params.ball_init_vel_noise));
}

BallFilter::Motion BallFilter::advanced(const BallParams& model, double dt) const {
  Motion m = state_;
  if (dt <= 0) {
    m.p_FB += m.v_FB * dt;  // backward: linear (a late frame is at most max_frame_lag old)
    return m;
  }
  const double speed = m.v_FB.norm();
  if (!(speed > 0)) return m;
  // The rest of the ball's path from speed `speed` is the two-phase model with its switch at
  // `switch_speed`: k_switch·(kick speed) while sliding, the current speed (no sliding) once rolling.
  double switch_speed = m.sliding ? model.k_switch * kick_speed_ : speed;
  if (switch_speed >= speed) {
    switch_speed = speed;
    m.sliding = false;
  }
  BallParams rest = model;
  rest.k_switch = switch_speed / speed;
  const BallPhases phases = ballPhases(rest, speed);
  const Vec2 u = m.v_FB / speed;
  m.p_FB += u * ballDistanceAt(phases, rest, dt);
  const double speed_after = ballSpeedAt(phases, rest, dt);
  m.v_FB = speed_after > 0 ? Vec2(u * speed_after) : Vec2::Zero();  // at rest: (0, 0), not −0
  if (dt >= phases.switch_time) m.sliding = false;
  return m;
}

double BallFilter::gateRadius(const TrackerParams& params, double t) const {
  return std::min(params.ball_gate_max, params.ball_gate + params.ball_gate_speed * std::abs(t - t_seen_));
}

void BallFilter::kalmanUpdate(const TrackerParams& params, const BallParams& model, double t, const Vec2& p_FB) {
  const double q = square(params.ball_accel_noise);
  if (t > t_) {
    state_ = advanced(model, t - t_);
    cov_.predict(t - t_, q);
    t_ = t;
  }
  const double tau = t - t_;  // ≤ 0
  const CvGain g = cov_.gain(tau, square(params.ball_pos_noise), q);
  const Vec2 innovation = p_FB - (state_.p_FB + state_.v_FB * tau);
  for (int axis = 0; axis < 2; ++axis) applyInnovation(g, innovation[axis], state_.p_FB[axis], state_.v_FB[axis]);
  cov_.apply(g);
  if (state_.sliding) {
    // Sliding since the kick at |acc_slide|: the kick speed this speed implies.
    kick_speed_ = state_.v_FB.norm() - model.acc_slide * (t_ - t_kick_);
    if (state_.v_FB.norm() <= model.k_switch * kick_speed_) state_.sliding = false;
  }
}

BallFilter::Outcome BallFilter::update(const TrackerParams& params, const BallParams& model, double t,
                                       const Vec2& p_FB) {
  const double q = square(params.ball_accel_noise);
  // The innovation against the prediction, on copies: a suspected kick leaves the state untouched.
  const Motion predicted = advanced(model, t - t_);
  CvCovariance cov = cov_;
  if (t > t_) cov.predict(t - t_, q);
  const double tau = std::min(0.0, t - t_);
  const CvGain g = cov.gain(tau, square(params.ball_pos_noise), q);
  const Vec2 innovation = p_FB - (predicted.p_FB + predicted.v_FB * tau);
  const double nis = innovation.squaredNorm() / g.s;
  t_seen_ = std::max(t_seen_, t);

  if (nis > params.ball_kick_nis) {
    if (pending_) {
      const Held held = *pending_;
      const double gate =
          std::min(params.ball_gate_max, params.ball_gate + params.ball_gate_speed * std::abs(t - held.t));
      if ((p_FB - held.p_FB).norm() <= gate) {
        // Case: a kick or collision, confirmed by two detections off the prediction.
        pending_.reset();
        restart(params, held.t, held.p_FB, /*sliding=*/true);
        kalmanUpdate(params, model, t, p_FB);
        return Outcome::kKickReset;
      }
    }
    // Case: the first detection off the prediction (or one far from the held one): hold it.
    pending_ = Held{t, p_FB};
    return Outcome::kKickSuspected;
  }
  // Case: the detection fits; a held one was an outlier.
  pending_.reset();
  kalmanUpdate(params, model, t, p_FB);
  return Outcome::kUpdated;
}

Vec2 BallFilter::predictedPosition(const BallParams& model, double t) const { return advanced(model, t - t_).p_FB; }

BallState BallFilter::stateAt(const BallParams& model, double t) const {
  const Motion m = advanced(model, t - t_);
  return BallState{m.p_FB, m.v_FB};
}

}  // namespace ssl
